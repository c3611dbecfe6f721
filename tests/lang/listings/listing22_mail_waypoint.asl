// Listing 22: mail robot movement - waypoint.
movement(waypoint).
+!waypoint(Location) : atLocation(Location,_) <- drive(stop).
+!waypoint(Location) : locationName(Location,[X,Y])
   <- !faceNext(Location); !drive(forward);
      -position(_,_); +position(X,Y); !waypoint(Location).
+!waypoint(Location).
