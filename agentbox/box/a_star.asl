// Agent in a Box: A* route planning, as the rule a_star/4 of Jason's a_star.asl.
//
// ?a_star(Current, Goal, Solution, Cost) gives Solution = [op(initial,Current), op(Op1,S1),
// ..., op(Opn,Goal)] and its Cost, searching with the agent's own successor rules
// suc(State, Next, Cost, Op) and heuristic h(State, Goal, H). The search itself is the internal
// action box.a_star, which asks those rules through the agent's logic engine.

a_star(Current, Goal, Solution, Cost) :- box.a_star(Current, Goal, Solution, Cost).
