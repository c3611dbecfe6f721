// A counting loop: one achievement goal per step, each a new event (Jason's `fib`/`count` shape).
!count(0).

+!count(N) : N < 100000 <- !count(N + 1).
+!count(N) <- .print("counted to ", N).
