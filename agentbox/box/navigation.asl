// Agent in a Box: navigation (paper §4.3.1, Listing 4).
//
// !navigate(Destination) plans a route with A* from where the robot is to Destination and
// follows it as a sequence of !waypoint(Next) goals, the first being the current location.
// The domain provides currentLocation(Name) (where the robot is, by name), the map
// locationName(Name, Coordinates) and possible(A, B), the search rules suc/4 and h/3, and
// plans for !waypoint(Location) — including one for a waypoint where the robot already is.

{ include("a_star.asl") }

navigation(navigate).

+!navigate(Destination) : currentLocation(Current)
   <- ?a_star(Current, Destination, Solution, Cost);
      for (.member(op(Action, Next), Solution)) {
         !waypoint(Next);
      }.
