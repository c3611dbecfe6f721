// Listing 10: grid agent successor state and heuristic definitions.
suc(Current,Next,1,up) :- ([X2,Y2] = [X1,Y1-1])
   & possible(Current,Next) & nameMatch(Current,[X1,Y1],Next,[X2,Y2]).
nameMatch(Current,CurrentPosition,Next,NextPosition) :-
   locationName(Current,CurrentPosition)
   & locationName(Next,NextPosition).
h(Current,Goal,H) :- H = math.sqrt(((X2-X1) * (X2-X1)) + ((Y2-Y1) * (Y2-Y1)))
   & nameMatch(Current,[X1,Y1],Goal,[X2,Y2]).
