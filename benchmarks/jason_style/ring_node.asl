// One node of a token ring (the shape of jason-lang/benchmarks `eval-token-ring-jason-c1`):
// node K passes the token to node K mod 500 + 1; node500 starts it, node whoever gets it at 0 ends.

!init.

+!init
   :  .my_name(Me) & .delete("node", Me, Digits) & .term2string(K, Digits) &
      Succ = K mod 500 + 1 & .concat("node", Succ, Next)
   <- +next(Next);
      if (.my_name(node500)) {
         .send(node1, achieve, token(50000))
      }.

+!token(0) <- .print("token passed 50000 times"); .stopMAS.
+!token(N) : next(X) <- .send(X, achieve, token(N - 1)).
+!token(N) <- .wait({+next(_)}, 100, _); !token(N).
