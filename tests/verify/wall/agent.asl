// Retries by a failure plan: each failed move leaves the failed plan under the handler, so
// the intention stack grows by two at every try (the state space is infinite).
+!reach <- move(forward).
-!reach <- .wait(10); !reach.
