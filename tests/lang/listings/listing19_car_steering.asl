// Listing 19: AirSim car steering behaviours ("declanation" is spelt as printed).
declination(7.5).
courseCorrection(TargetBearing,Correction)
   :- compass(CurrentBearing) & declanation(Declanation)
   & (Correction = TargetBearing - (CurrentBearing + Declanation)).
steeringSetting(TargetBearing,1)
   :- courseCorrection(TargetBearing,Correction) & (Correction >= 20).
steeringSetting(TargetBearing,-1)
   :- courseCorrection(TargetBearing,Correction) & (Correction <= -20).
steeringSetting(TargetBearing,Correction/180)
   :- courseCorrection(TargetBearing,Correction)
   & (Correction < 20) & (Correction > -20).
lkaSteering(Steering) :- lane(Steering,A,B,C,D) & ((not (C == 0)) | (not (D == 0))).
movement(controlSteering).
+!controlSteering(Bearing,LkaSetting)
   : steeringSetting(Bearing,Steering)
   & ((not lkaSteering(_)) | (LkaSetting == lkaOff))
   <- steering(Steering).
+!controlSteering(Bearing,lkaOn) : lkaSteering(Steering) <- steering(Steering).
+!controlSteering(_,_).
