// Listing 8 of the paper as printed: the trigger line of the first plan is lost and one
// context misspells lowResource. (tests/lang/listings/listing08_resource.asl restores the
// trigger and keeps the typo.)
health(resource).
health(replenishResource).
   : docked(false)
   & lowResource(State)
   <- if (mission(Name,Parameters)) {
         .drop_all_intentions;
         !replenishResource;
         !mission(Name,Parameters);
      } else {
         !replenishResource;
      }.
+!replenishResource : lowRersource(_) & docked(false) & stationLocation(Station)
   <- !navigate(Station); station(dock); !replenishResource.
+!replenishResource : fullResource(_) & docked(true)
   <- station(undock).
+!replenishResource
   <- !replenishResource.
lowResource(State) :- resource(State) & resourceMin(Min) & State <= Min.
fullResource(State) :- resource(State) & resourceMax(State).
