// Many beliefs: add 4,000, then test each one in a plan's context.
!start.

+!start
   <- for (.range(I, 1, 4000)) {
         +item(I)
      };
      for (.range(I, 1, 4000)) {
         !check(I)
      };
      .count(item(_), C);
      .print(C, " beliefs added and found").

+!check(I) : item(I).
+!check(I) <- .print("missing ", I).
