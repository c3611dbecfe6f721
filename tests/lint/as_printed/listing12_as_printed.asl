// Listing 12 of the paper as printed: the trigger has no "+".
safety(pedestrian).
@pedestrianAvoidance[atomic]
pedestrian(_) <- honk(horn).
