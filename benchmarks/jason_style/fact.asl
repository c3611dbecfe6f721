// The factorial of 400, tail-recursive, computed 1,000 times (the shape of jason-lang/benchmarks `fat`).
!start(400).

+!start(N)
   <- for (.range(I, 1, 1000)) {
         !fact(N, 1, X)
      };
      !fact(10, 1, Ten);
      .print("1000 factorials of ", N, "; 10! = ", Ten).

// accumulator version: the recursive call is the last step of the plan
+!fact(1, A, A).
+!fact(N, A, X) <- !fact(N - 1, N * A, X).
