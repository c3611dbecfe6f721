// Agent in a Box: resource management (paper §4.3.4, Listing 8, as its text describes it).
//
// When the perceived resource(State) is low and the robot is not docked, any mission is
// dropped, the robot goes to its station, docks, waits until the resource is full, undocks
// and resumes the mission in an intention of its own (!!resumeMission). The mental note replenishing keeps the plan from
// starting again while it is already replenishing. The printed listing lacks that note, lost
// its trigger line and tests fullResource by equality; the first plan is atomic so that no
// other intention moves the robot between the low reading and the dropping of the mission
// (see docs/box.md).
//
// The domain provides the percepts resource(State) and docked(true|false), the beliefs
// resourceMin(Min), resourceMax(Max) and stationLocation(Station), and the actions
// station(dock) and station(undock).

health(resource).
health(replenishResource).

lowResource(State) :- resource(State) & resourceMin(Min) & State <= Min.
fullResource(State) :- resource(State) & resourceMax(Max) & State >= Max.

@replenishWhenLow[atomic]
+resource(State)
   : docked(false) & lowResource(State) & not replenishing
   <- +replenishing;
      if (mission(_, _)) {
         .drop_all_intentions;
         .drop_desire(resumeMission);
      }
      !!replenishResource.

+!replenishResource : lowResource(_) & docked(false) & stationLocation(Station)
   <- !navigate(Station);
      station(dock);
      !replenishResource.

+!replenishResource : fullResource(_) & docked(true)
   <- station(undock);
      -replenishing;
      !!resumeMission.

+!replenishResource
   <- !replenishResource.
