// Listing 25: mail robot obstacle avoidance.
// The printed label "@Bumper" starts with a capital, which Jason reads as a variable and
// rejects as a plan label; it is written "@bumper" here.
safety(bumper).
@bumper[atomic]
+bumper(pressed) <- !turn(left); !move(0.5,-3,10); !turn(left).
