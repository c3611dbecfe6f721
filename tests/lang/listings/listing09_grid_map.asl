// Listing 9: partial grid agent map.
locationName(a,[0,0]).
locationName(b,[1,0]).
possible(a,b).
