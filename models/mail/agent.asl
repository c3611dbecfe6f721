// The mail delivery robot (paper §4.4.3, Listings 20-25): only the domain's part. Mission
// management, navigation with A*, resource management and the behaviour priorities come from
// the Agent in a Box library. The lab's map (locationName/2, possible/2), where the robot
// starts (position/2, direction/1), the station and the battery bounds come from the scenario.

{ include("box/box.asl") }

// Missions arrive as messages from the user interface (the agent `user`):
// achieve mission(collectAndDeliverMail, [Sender, Receiver]), handled as Jason handles any
// achieve message (a new intention for +!mission(...)[source(user)]).

// ---- the mission (Listing 20) -------------------------------------------------------------
//
// Listing 20 tests Goal = 'collectAndDeliverMail'. Under Jason 3.3 a quoted atom is not the
// plain atom collectAndDeliverMail a user sends, so the plan would never apply; this agent
// writes the plain atom (docs/mail.md).

+!mission(Goal, Parameters)
   : Goal = collectAndDeliverMail & Parameters = [Sender, Receiver]
   <- +mission(Goal, Parameters);
      !collectAndDeliverMail(Sender, Receiver);
      -mission(Goal, Parameters).

mission(collectAndDeliverMail).
+!collectAndDeliverMail(Sender, Receiver) <- !collectMail(Sender); !deliverMail(Receiver).

mission(collectMail).
+!collectMail(Sender) : not haveMail <- !navigate(Sender); +haveMail.
+!collectMail(Sender).

mission(deliverMail).
+!deliverMail(Receiver) : haveMail <- !navigate(Receiver); -haveMail.
+!deliverMail(Receiver).

// ---- the map (Listing 21) -----------------------------------------------------------------

suc(Current, Next, Range, drive)
   :- possible(Current, Next) & locationName(Current, [X1, Y1])
    & locationName(Next, [X2, Y2]) & range(X1, Y1, X2, Y2, Range).

h(Current, Goal, Range)
   :- locationName(Current, [X1, Y1]) & locationName(Goal, [X2, Y2])
    & range(X1, Y1, X2, Y2, Range).

range(X1, Y1, X2, Y2, Range) :- Range = math.sqrt(((X2 - X1) * (X2 - X1)) + ((Y2 - Y1) * (Y2 - Y1))).

atLocation(Location, 0) :- locationName(Location, [X, Y]) & position(X, Y).

// the box's navigation asks where the robot is by name
currentLocation(Location) :- atLocation(Location, _).

// ---- movement: waypoints (Listing 22) -----------------------------------------------------

movement(waypoint).
+!waypoint(Location) : atLocation(Location, _) <- drive(stop).
+!waypoint(Location) : locationName(Location, [X, Y])
   <- !faceNext(Location);
      !drive(forward);
      -position(_, _);
      +position(X, Y);
      !waypoint(Location).
+!waypoint(Location).

// ---- movement: facing the next location (Listing 23, with the rules it leaves out) --------

movement(faceNext).
+!faceNext(Next)
   : direction(CurrentDirection) & directionToNext(Next, NewDirection)
   & face(CurrentDirection, NewDirection, TurnAction)
   <- !turn(TurnAction);
      -direction(_);
      +direction(NewDirection).
+!faceNext(Next).

directionToNext(Next, e) :- position(X1, _) & locationName(Next, [X2, _]) & X1 < X2.
directionToNext(Next, w) :- position(X1, _) & locationName(Next, [X2, _]) & X1 > X2.
directionToNext(Next, n) :- position(_, Y1) & locationName(Next, [_, Y2]) & Y1 < Y2.
directionToNext(Next, s) :- position(_, Y1) & locationName(Next, [_, Y2]) & Y1 > Y2.

face(Old, New, left)
   :- (Old == s & New == e) | (Old == e & New == n) | (Old == n & New == w) | (Old == w & New == s).
face(Old, New, right)
   :- (Old == s & New == w) | (Old == w & New == n) | (Old == n & New == e) | (Old == e & New == s).
face(Old, New, around)
   :- (Old == s & New == n) | (Old == n & New == s) | (Old == e & New == w) | (Old == w & New == e).
face(Old, Old, none).

// ---- movement: turning and driving (Listing 24) -------------------------------------------

movement(turn).
+!turn(left) : turnRate(X, Y) <- !move(X, Y, 2).
+!turn(right) : turnRate(X, Y) <- !move(0 - X, 0 - Y, 2).
+!turn(around) : turnRate(X, Y) <- !move(X, Y, 4).
+!turn(_).

movement(drive).
// Only forward and backward are ever adopted; driveRate/2 is a fact of this file, which
// nothing removes, so these plans cover every drive the agent asks for.
+!drive(forward) : driveRate(X, Y) <- !move(X, Y, 5).
+!drive(backward) : driveRate(X, Y) <- !move(0 - X, 0 - Y, 5).

movement(move).
+!move(X, Y, Count) : Count > 0 <- drivexy(X, Y); !move(X, Y, Count - 1).
+!move(_, _, _).

turnRate(0, 4.1).
driveRate(0.5, 0).

// ---- safety: the bumper (Listing 25) ------------------------------------------------------

safety(bumper).

// Listing 25 as the paper has it: the atomic bumper plan drives the manoeuvre through the
// movement goals !turn and !move in its own intention, so nothing else runs until it is over;
// agentbox lint's AB301 (an atomic plan adopting lower-category goals) is what is meant here.
@bumper[atomic]
+bumper(pressed) <- !turn(left); !move(0.5, -3, 10); !turn(left).
