// Agent in a Box: the whole behaviour framework (include this one file).

{ include("priorities.asl") }
{ include("mission.asl") }
{ include("navigation.asl") }
{ include("map_update.asl") }
{ include("resource.asl") }
