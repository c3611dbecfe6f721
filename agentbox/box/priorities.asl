// Agent in a Box: behaviour categories and their priority order (paper §4.2, Fig. 3).
//
// A category belief names the trigger of a kind of behaviour: safety(pedestrian) says that
// events on pedestrian(...) are safety behaviour. The prioritised event selection takes, in
// this order, the first pending event of the first category that has one. An agent may state
// its own order with its own behaviour_priority/1 belief (the first one counts).

behaviour_priority([safety, health, map, mission, navigation, movement]).
