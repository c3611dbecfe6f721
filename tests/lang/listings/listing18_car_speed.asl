// Listing 18: AirSim speed control behaviours.
speedSetting(0).
movement(controlSpeed).
+!controlSpeed(Speed) : speedSetting(Old) & (Old \== Speed)
   <- -speedSetting(_); +speedSetting(Speed); setSpeed(Speed).
+!controlSpeed(Speed) : not speedSetting(_) <- +speedSetting(Speed); setSpeed(Speed).
+!controlSpeed(_).
