// The corridor robot (docs/models.md): walk forward to the end, waiting while the door is shut.

+!reach : pos(X) & end(X) <- .print("reached the end at ", X).
+!reach : door(closed) <- !reach.           // wait a round: the door opens again
+!reach <- move(forward); !reach.           // a retry in tail position: the stack stays flat
-!reach <- !reach.                          // the door shut as we moved: try again
