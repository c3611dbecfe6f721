// Agent in a Box: map update on an unmapped obstacle (paper §4.3.3, Listing 7).
//
// When the robot perceives an obstacle where its map says it can go, the edge leaves the map
// and whatever the robot was doing is dropped and taken up again (!resumeMission), which plans
// a new route. The domain translates what obstacle(X) perceives into the location it blocks
// with the rule obstacleLocation(X, Location) (for percepts naming locations:
// obstacleLocation(L, L)).
//
// The plan is atomic and re-adopts with !! (Listing 7 is neither): once selected it runs to its
// end before any other intention takes a step, so a waypoint plan cannot move the robot into
// the obstacle between the map update and the dropping of the old route. A !!resumeMission
// still pending from an earlier interruption is an external event, which .drop_all_intentions
// keeps (as Jason does), so it is dropped too: one resumption, not two (see docs/box.md).

map(obstacle).

@updateMap[atomic]
+obstacle(Seen)
   : currentLocation(Current)
   & obstacleLocation(Seen, Next)
   & possible(Current, Next)
   <- -possible(Current, Next);
      if (mission(_, _) | replenishing) {
         .drop_all_intentions;
         .drop_desire(resumeMission);
         !!resumeMission;
      }.
