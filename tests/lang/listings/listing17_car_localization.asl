// Listing 17: AirSim car localization rules.
nearLocation(Location,Range) :- gps(CurLat,CurLon) & locationName(Location,[Lat,Lon])
   & navigation.range(CurLat,CurLon,Lat,Lon,Range) & Range < 20.
atLocation(Location,Range) :- gps(CurLat,CurLon) & locationName(Location,[Lat,Lon])
   & navigation.range(CurLat,CurLon,Lat,Lon,Range) & Range < 7.
nearestLocation(Location,Range) :- gps(CurLat,CurLon) & locationName(Location,[Lat,Lon])
   & locationName(OtherLocation,[OtherLat,OtherLon])
   & OtherLocation \== Location & navigation.range(CurLat,CurLon,Lat,Lon,Range)
   & navigation.range(CurLat,CurLon,OtherLat,OtherLon,OtherRange)
   & Range < OtherRange.
destinationRange(Location,Range) :- locationName(Location,[DestLat,DestLon])
   & gps(CurLat,CurLon) & navigation.range(CurLat,CurLon,DestLat,DestLon,Range).
destinationBearing(Location,Bearing) :- locationName(Location,[DestLat,DestLon])
   & gps(CurLat,CurLon) & navigation.bearing(CurLat,CurLon,DestLat,DestLon,Bearing).
