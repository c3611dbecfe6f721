"""The outcome of a check: verdict, why it is incomplete if it is, statistics and trace."""

from __future__ import annotations

import builtins
import enum
from dataclasses import dataclass
from typing import Any

from checker.trace import Trace


class Verdict(enum.StrEnum):
    """`holds` and `violated` are definitive; `incomplete` means a limit stopped the search."""

    HOLDS = "holds"
    VIOLATED = "violated"
    INCOMPLETE = "incomplete"


@dataclass(frozen=True)
class Result:
    """What `check` found, with the figures of the search that found it."""

    verdict: Verdict
    property: str
    reason: str | None = None
    violation: str | None = None
    states: int = 0
    transitions: int = 0
    product_states: int | None = None
    max_depth: int = 0
    seconds: float = 0.0
    peak_memory_mb: float = 0.0
    fingerprint_collision_probability: float | None = None
    trace: Trace | None = None
    automaton_states: int | None = None

    @builtins.property
    def holds(self) -> bool:
        return self.verdict is Verdict.HOLDS

    @builtins.property
    def violated(self) -> bool:
        return self.verdict is Verdict.VIOLATED

    @builtins.property
    def incomplete(self) -> bool:
        return self.verdict is Verdict.INCOMPLETE

    def to_json(self) -> dict[str, Any]:
        return {
            "verdict": str(self.verdict),
            "property": self.property,
            "reason": self.reason,
            "violation": self.violation,
            "states": self.states,
            "transitions": self.transitions,
            "product_states": self.product_states,
            "automaton_states": self.automaton_states,
            "max_depth": self.max_depth,
            "seconds": round(self.seconds, 6),
            "peak_memory_mb": round(self.peak_memory_mb, 3),
            "fingerprint_collision_probability": self.fingerprint_collision_probability,
            "trace": self.trace.to_json() if self.trace is not None else None,
        }

    def summary(self) -> str:
        """A few lines for people: verdict, statistics, collision estimate."""
        head = f"{self.property}: {self.verdict}"
        if self.violation:
            head += f" ({self.violation})"
        if self.reason:
            head += f" — {self.reason}"
        stats = f"{self.states:,} states, {self.transitions:,} transitions"
        if self.product_states is not None:
            stats += f", {self.product_states:,} product states"
        stats += (
            f", depth {self.max_depth:,}, {self.seconds:.2f} s, "
            f"peak memory {self.peak_memory_mb:,.0f} MB"
        )
        lines = [head, stats]
        if self.fingerprint_collision_probability is not None:
            lines.append(
                "The probability of a fingerprint collision is about "
                f"{self.fingerprint_collision_probability:.1e} (n²/2^65 for n states)"
            )
        return "\n".join(lines)
