// Listing 7: map update.
map(obstacle).
+obstacle(Next)
   : position(Location)
   & locationName(Current,Location)
   & possible(Current,Next)
   <- -possible(Current,Next);
      if (mission(Name,Parameters)) {
         .drop_all_intentions;
         !mission(Name,Parameters);
      }.
