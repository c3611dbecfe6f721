// Listing 23: mail robot movement - excerpts of faceNext.
position(0,0).
direction(e).
movement(faceNext).
+!faceNext(Next) : direction(CurrentDirection) & directionToNext(Next,NewDirection)
   & face(CurrentDirection,NewDirection,TurnAction)
   <- !turn(TurnAction); -direction(_); +direction(NewDirection).
+!faceNext(Next).
directionToNext(Next,e) :- position(X1,_) & locationName(Next,[X2,_]) & X1 < X2.
face(OldDirection,NewDirection,left)
   :- ((OldDirection == s) & (NewDirection == e)) | ((OldDirection == e)
   & (NewDirection == n)) | ((OldDirection == n)
   & (NewDirection == w)) | ((OldDirection == w) & (NewDirection == s)).
movement(drive).
