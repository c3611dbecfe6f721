// Listing 24: mail robot movement - turn, drive, and move.
movement(turn).
+!turn(left) : turnRate(X,Y) <- !move(X,Y,2).
+!turn(right) : turnRate(X,Y) <- !move(0-X,0-Y,2).
+!turn(around) : turnRate(X,Y) <- !move(X,Y,4).
+!turn(_).
movement(drive).
+!drive(forward) : driveRate(X,Y) <- !move(X,Y,5).
+!drive(backward) : driveRate(X,Y) <- !move(0-X,0-Y,5).
movement(move).
+!move(X,Y,Count) : Count > 0 <- drivexy(X,Y); !move(X,Y,Count-1).
turnRate(0,4.1).
driveRate(0.5,0).
