// Agent in a Box: mission management (paper §4.3.2, Listing 5).
//
// !mission(Goal, Parameters) runs a mission while the mental note mission(Goal, Parameters)
// is believed, so that a plan that drops every intention can take the mission up again.
// !resumeMission does that: it finishes replenishing first when that was under way
// (resource.asl), then adopts the noted mission again. A domain adds its own missions as
// further +!mission plans that set and clear the same note.

mission(mission).
mission(resumeMission).

+!mission(Goal, Parameters) : Goal = navigate & Parameters = [Destination]
   <- +mission(Goal, Parameters);
      !navigate(Destination);
      -mission(Goal, Parameters).

+!resumeMission : replenishing <- !replenishResource.
+!resumeMission : mission(Name, Parameters) <- !mission(Name, Parameters).
+!resumeMission.
