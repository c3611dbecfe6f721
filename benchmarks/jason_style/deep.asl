// Plan recursion 100,000 deep, not in tail position: each plan waits for its subgoal, then
// binds a variable, so every intended means stays on the intention's stack until the bottom.
!start(100000).

+!start(N) <- !g(N); .print("recursed ", N, " deep").

+!g(N) : N > 0 <- !g(N - 1); X = N.
+!g(0).
