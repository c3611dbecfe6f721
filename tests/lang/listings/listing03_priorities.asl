// Listing 3: behaviour prioritisation beliefs.
safety(pedestrian).
health(resource).
map(mapUpdate).
map(obstacle).
mission(mission).
navigation(navigate).
movement(waypoint).
