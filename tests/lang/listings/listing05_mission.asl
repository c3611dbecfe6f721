// Listing 5: mission management.
+!mission(Goal,Parameters) : Goal = navigate & Parameters = [Destination]
   <- +mission(Goal,Parameters); !navigate(Destination); -mission(Goal,Parameters).
