// Listing 14: AirSim car navigation successor state and heuristic definitions.
suc(Current,Next,Range,drive)
   :- possible(Current,Next)
   & locationName(Current,[CurLat,CurLon])
   & locationName(Next,[NextLat,NextLon])
   & navigation.range(CurLat,CurLon,NextLat,NextLon,Range).
h(Current,Goal,Range)
   :- locationName(Current,[CurLat,CurLon])
   & locationName(Goal,[GoalLat,GoalLon])
   & navigation.range(CurLat,CurLon,GoalLat,GoalLon,Range).
