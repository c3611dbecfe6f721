// Listing 21: mail robot map rules.
suc(Current,Next,Range,drive) :- possible(Current,Next) & locationName(Current,[X1,Y1])
   & locationName(Next,[X2,Y2]) & range(X1,Y1,X2,Y2,Range).
h(Current,Goal,Range) :- locationName(Current,[X1,Y1]) & locationName(Goal,[X2,Y2])
   & range(X1,Y1,X2,Y2,Range).
range(X1,Y1,X2,Y2,Range)
   :- Range = math.sqrt(((X2-X1) * (X2-X1)) + ((Y2-Y1) * (Y2-Y1))).
atLocation(Location,0) :- locationName(Location,[X,Y]) & position(X,Y).
