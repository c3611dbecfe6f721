// Listing 11: example movement plan and rules.
movement(waypoint).
+!waypoint(Next)
   : position(X,Y) & locationName(Current,[X,Y]) & possible(Current,Next)
   & direction(Current,Next,Direction)
   <- move(Direction).
direction(Current,Next,up)
   :- possible(Current,Next) & locationName(Current,[X,Y]) & locationName(Next,[X,Y-1]).
direction(Current,Next,down)
   :- possible(Current,Next) & locationName(Current,[X,Y]) & locationName(Next,[X,Y+1]).
direction(Current,Next,left)
   :- possible(Current,Next) & locationName(Current,[X,Y]) & locationName(Next,[X-1,Y]).
direction(Current,Next,right)
   :- possible(Current,Next) & locationName(Current,[X,Y]) & locationName(Next,[X+1,Y]).
