// The grid robot (paper §4.4.1): only the domain's part. Everything generic — mission
// management, navigation with A*, map update, resource management and the behaviour
// priorities — comes from the Agent in a Box library. The map (locationName/2, possible/2),
// the station and the resource bounds come from the scenario.

{ include("box/box.asl") }

// ---- where the robot is, and the map's geometry ----------------------------------------

currentLocation(L) :- position(X, Y) & locationName(L, [X, Y]).

offset(up, 0, -1).
offset(down, 0, 1).
offset(left, -1, 0).
offset(right, 1, 0).

// the location an obstacle percept (a direction) blocks, for the map update
obstacleLocation(Dir, Next)
   :- currentLocation(Current)
    & locationName(Current, [X, Y])
    & offset(Dir, DX, DY)
    & locationName(Next, [X + DX, Y + DY]).

// ---- A*: successor states and heuristic (Listing 10) -----------------------------------

suc(Current, Next, 1, Dir) :- possible(Current, Next) & direction(Current, Next, Dir).

nameMatch(Current, CurrentPosition, Next, NextPosition)
   :- locationName(Current, CurrentPosition)
    & locationName(Next, NextPosition).

h(Current, Goal, H)
   :- H = math.sqrt(((X2 - X1) * (X2 - X1)) + ((Y2 - Y1) * (Y2 - Y1)))
    & nameMatch(Current, [X1, Y1], Goal, [X2, Y2]).

// ---- movement (Listing 11) -------------------------------------------------------------

movement(waypoint).

+!waypoint(Next) : currentLocation(Next).

+!waypoint(Next)
   : currentLocation(Current) & possible(Current, Next) & direction(Current, Next, Direction)
   <- move(Direction).

direction(Current, Next, Dir)
   :- possible(Current, Next)
    & locationName(Current, [X, Y])
    & offset(Dir, DX, DY)
    & locationName(Next, [X + DX, Y + DY]).

// ---- safety: pedestrians (Listing 12) ----------------------------------------------------
//
// Listing 12 honks once, on +pedestrian(_). A pedestrian that steps into the cell another has
// just left is not a change of percept, so it makes no new event, and the robot would drive
// into it (agentbox check finds this: docs/box.md). The plan keeps honking, still atomic, for as
// long as a pedestrian is perceived in that direction.

safety(pedestrian).
safety(giveWay).

@pedestrianAvoidance[atomic]
+pedestrian(Direction) <- honk(horn); !giveWay(Direction).

+!giveWay(Direction) : pedestrian(Direction) <- honk(horn); !giveWay(Direction).
+!giveWay(_).
