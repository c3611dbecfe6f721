// Listing 6: simple obstacle avoidance.
safety(pedestrian).
@obstacleAvoid[atomic]
+pedestrian(blocking) <- drive(stop).
