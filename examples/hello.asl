// A first agent: it greets, counts to three and says goodbye.

greeting("Hello, world!").

!start.

+!start : greeting(G)
   <- .print(G);
      !count(1).

+!count(N) : N <= 3
   <- .print("count ", N);
      !count(N + 1).

+!count(N) : N > 3
   <- .print("done").
