// Breadth-first search from 0 to a goal, moving +1 or +2, first by a recursive rule, then by
// recursive plans, 10 times each (the shape of jason-lang/benchmarks `search`): the open list is a list of
// paths p([Newest, ..., 0]), expanded with .findall and appended with .concat.

next_state(S, T) :- T = S + 2.
next_state(S, T) :- T = S + 1.

bfs([p([Goal | Path]) | _], Goal, p([Goal | Path])).
bfs([p([S | Path]) | Open], Goal, Found) :-
    S \== Goal &
    .findall(p([T, S | Path]), (next_state(S, T) & not .member(T, [S | Path])), More) &
    .concat(Open, More, Open2) &
    bfs(Open2, Goal, Found).

+!bfs([p([Goal | Path]) | _], Goal, p([Goal | Path])).
+!bfs([p([S | Path]) | Open], Goal, Found)
   :  S \== Goal
   <- .findall(p([T, S | Path]), (next_state(S, T) & not .member(T, [S | Path])), More);
      .concat(Open, More, Open2);
      !bfs(Open2, Goal, Found).

!start(17).

+!start(Goal)
   <- for (.range(I, 1, 9)) {
         ?bfs([p([0])], Goal, ByRule)
      };
      for (.range(I, 1, 9)) {
         !bfs([p([0])], Goal, ByPlan)
      };
      ?bfs([p([0])], Goal, R);
      !bfs([p([0])], Goal, P);
      .print("by rule ", R, ", by plan ", P).

-!start(Goal) <- .print("no path to ", Goal).
