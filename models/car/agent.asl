// The car (paper §4.4.2, Listings 14-19): only the domain's part. Mission management,
// navigation with A* and the behaviour priorities come from the Agent in a Box library; the
// map (locationName(Post, [Lat, Lon]) and possible/2) comes from the scenario; the range and
// bearing between two points are the model's internal actions (models/car/actions.py).

{ include("box/box.asl") }

// ---- where the car is (Listing 17) -----------------------------------------------------------

rangeTo(Location, Range)
   :- gps(Lat, Lon)
    & locationName(Location, [ToLat, ToLon])
    & navigation.range(Lat, Lon, ToLat, ToLon, Range).

nearLocation(Location, Range) :- rangeTo(Location, Range) & Range < 20.
atLocation(Location, Range) :- rangeTo(Location, Range) & Range < 7.

// the post no other post is nearer than (Listing 17's rule finds a post nearer than SOME
// other post, which is the nearest only on a map of two)
nearestLocation(Location, Range)
   :- rangeTo(Location, Range) & not (rangeTo(Other, Closer) & Closer < Range).

currentLocation(Location) :- nearestLocation(Location, _).

destinationBearing(Location, Bearing)
   :- gps(Lat, Lon)
    & locationName(Location, [ToLat, ToLon])
    & navigation.bearing(Lat, Lon, ToLat, ToLon, Bearing).

// ---- A*: successor states and heuristic on latitude and longitude (Listing 14) ---------------

suc(Current, Next, Range, drive)
   :- possible(Current, Next)
    & locationName(Current, [Lat, Lon])
    & locationName(Next, [NextLat, NextLon])
    & navigation.range(Lat, Lon, NextLat, NextLon, Range).

h(Current, Goal, Range)
   :- locationName(Current, [Lat, Lon])
    & locationName(Goal, [GoalLat, GoalLon])
    & navigation.range(Lat, Lon, GoalLat, GoalLon, Range).

// ---- obstacle avoidance: a safety behaviour, atomic (Listing 15) ------------------------------

// The box's map behaviour also ranks obstacle (map(obstacle)); this makes obstacle events safety
// events, the higher category, which is the one that counts (agentbox lint reports it as AB304).
safety(obstacle).

@obstacleAvoidance[atomic]
+obstacle(Distance) : Distance < 5 <- steering(-0.3).

// ---- driving to a waypoint (Listing 16) ------------------------------------------------------
//
// Each plan but the first takes the goal up again, so the car keeps driving until it is there.

movement(waypoint).

+!waypoint(Location) : atLocation(Location, _)
   <- !controlSpeed(0);
      !controlSteering(0, lkaOff).

+!waypoint(Location)
   : nearLocation(Location, _) & not atLocation(Location, _)
   & destinationBearing(Location, Bearing)
   <- !controlSteering(Bearing, lkaOff);
      !controlSpeed(3);
      !waypoint(Location).

+!waypoint(Location)
   : not nearLocation(Location, _) & destinationBearing(Location, Bearing)
   <- !controlSteering(Bearing, lkaOn);
      !controlSpeed(8);
      !waypoint(Location).

+!waypoint(Location) <- !waypoint(Location).

// ---- speed control (Listing 18) --------------------------------------------------------------
//
// The mental note speedSetting(S) remembers the speed last set, so that it is set only when it
// changes.

speedSetting(0).

movement(controlSpeed).

+!controlSpeed(Speed) : speedSetting(Old) & Old \== Speed
   <- -speedSetting(_);
      +speedSetting(Speed);
      setSpeed(Speed).

+!controlSpeed(Speed) : not speedSetting(_)
   <- +speedSetting(Speed);
      setSpeed(Speed).

+!controlSpeed(_).

// ---- steering control (Listing 19) -----------------------------------------------------------
//
// The compass reads the magnetic bearing: the true one is the reading plus the declination.
// The correction to a target bearing is taken the short way round (Listing 19 subtracts only,
// so that heading west, -90, for a target to the south, 180, it would turn 270 degrees right).

declination(7.5).

courseCorrection(Target, Correction)
   :- compass(Bearing) & declination(Declination)
    & shortWay(Target - (Bearing + Declination), Correction).

shortWay(Angle, Short) :- Angle > 180 & Short = Angle - 360.
shortWay(Angle, Short) :- Angle <= -180 & Short = Angle + 360.
shortWay(Angle, Angle) :- Angle > -180 & Angle <= 180.

// full lock beyond 20 degrees off course, a gentle correction (divided by 180) within
steeringSetting(Target, 1) :- courseCorrection(Target, Correction) & Correction >= 20.
steeringSetting(Target, -1) :- courseCorrection(Target, Correction) & Correction <= -20.
steeringSetting(Target, Steering)
   :- courseCorrection(Target, Correction) & Correction < 20 & Correction > -20
    & Steering = Correction / 180.

// the lane-keep assist's steering, when it sees the lane (a curb's line is not all zeros)
lkaSteering(Steering) :- lane(Steering, _, _, C, D) & (C \== 0 | D \== 0).

movement(controlSteering).

+!controlSteering(Bearing, Lka)
   : steeringSetting(Bearing, Steering) & (not lkaSteering(_) | Lka == lkaOff)
   <- steering(Steering).

+!controlSteering(_, lkaOn) : lkaSteering(Steering) <- steering(Steering).

+!controlSteering(_, _).
