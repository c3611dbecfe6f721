// Listing 8: resource management plans and rules.
// The printed listing lost its trigger line; "+resource(State)" is restored from the text
// ("The first plan in the listing triggers on the addition of the resource(State) belief").
// The misspelt "lowRersource" of the printed context is kept as printed.
health(resource).
health(replenishResource).
+resource(State)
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
