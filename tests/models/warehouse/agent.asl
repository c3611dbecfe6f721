// A warehouse robot on a 6x6 floor with cells named by aisle and bay (a1 .. f6), built on the
// same Agent in a Box files as the grid robot: only the domain's part is here. It perceives
// where it is as at(Cell), blocked cells next to it as obstacle(Cell), a person next to it as
// person(Cell), its charge as resource(N) and docked(true|false); it acts with go(Cell),
// beep, station(dock) and station(undock).

{ include("box/box.asl") }

currentLocation(Cell) :- at(Cell).

// the obstacle percept names the cell it blocks
obstacleLocation(Cell, Cell).

suc(Current, Next, 1, go(Next)) :- possible(Current, Next).

h(Current, Goal, H)
   :- locationName(Current, [X1, Y1])
    & locationName(Goal, [X2, Y2])
    & H = math.abs(X2 - X1) + math.abs(Y2 - Y1).

movement(waypoint).

+!waypoint(Next) : currentLocation(Next).
+!waypoint(Next) : currentLocation(Current) & possible(Current, Next) <- go(Next).

safety(person).

@beepAtPeople[atomic]
+person(_) <- beep.
