// Listing 8 read past its lost trigger: the plan that line started is gone, so the category
// belief health(resource) names a trigger no plan has.
health(resource).
health(replenishResource).
+!replenishResource : lowRersource(_) & docked(false) & stationLocation(Station)
   <- !navigate(Station); station(dock); !replenishResource.
+!replenishResource : fullResource(_) & docked(true)
   <- station(undock).
+!replenishResource
   <- !replenishResource.
lowResource(State) :- resource(State) & resourceMin(Min) & State <= Min.
fullResource(State) :- resource(State) & resourceMax(State).
