// Listing 12: grid agent obstacle avoidance.
// The printed listing writes the trigger without its "+"; it is restored here.
safety(pedestrian).
@pedestrianAvoidance[atomic]
+pedestrian(_) <- honk(horn).
