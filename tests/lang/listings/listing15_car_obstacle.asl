// Listing 15: AirSim car obstacle avoidance behaviour.
safety(obstacle).
@obstacleAvoidance[atomic]
+obstacle(Distance) : (Distance < 5) <- steering(-0.3).
