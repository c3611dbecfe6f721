// Agent in a Box: the whole behaviour framework (include this one file).
//
// Each behaviour declares the categories of its triggers (mission(mission), map(obstacle),
// health(resource)...). The prioritised selection takes events by category in the paper's
// order, safety > health > map > mission > navigation > movement (Fig. 3); an agent states
// another order with a belief behaviour_priority([...]) of its own.

{ include("mission.asl") }
{ include("navigation.asl") }
{ include("map_update.asl") }
{ include("resource.asl") }
