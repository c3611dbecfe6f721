// Listing 4: navigation plan.
{ include("a_star.asl") }
navigation(navigate).
+!navigate(Destination) : position(X,Y) & locationName(Current,[X,Y])
   <- ?a_star(Current,Destination,Solution,Cost);
      for (.member(op(Action,NextPosition),Solution)) { !waypoint(NextPosition); }.
