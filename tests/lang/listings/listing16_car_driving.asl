// Listing 16: AirSim car driving behaviours.
movement(waypoint).
+!waypoint(Location)
   : atLocation(Location,_)
   <- !controlSpeed(0); !controlSteering(0,lkaOff).
+!waypoint(Location)
   : nearLocation(Location,_) & (not atLocation(Location,_))
   & destinationBearing(Location,Bearing)
   <- !controlSteering(Bearing,lkaOff); !controlSpeed(3); !waypoint(Location).
+!waypoint(Location)
   : (not nearLocation(Location,_)) & destinationBearing(Location,Bearing)
   <- !controlSteering(Bearing,lkaOn); !controlSpeed(8); !waypoint(Location).
+!waypoint(Location) <- !waypoint(Location).
