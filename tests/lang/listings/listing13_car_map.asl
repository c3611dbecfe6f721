// Listing 13: excerpt of the AirSim car map definition.
locationName(post1,[47.6414823712,-122.140364991]).
locationName(post2,[47.6426242556,-122.140354517]).
possible(post1,post2).
