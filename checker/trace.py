"""Counterexamples: a finite path for safety violations, a lasso for liveness violations.

Each step records the label of the transition that led to it (None for the first step), the
state itself, its text (the system's `describe(state)` or `str(state)`) and the atoms of the
property that hold there. A lasso repeats from `loop_start` after its last step, through the
transition labelled `loop_label`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Step:
    """One state of a counterexample and how it was reached."""

    label: str | None
    state: Any
    text: str
    atoms: tuple[str, ...]

    def to_json(self) -> dict[str, Any]:
        return {"label": self.label, "state": self.text, "atoms": list(self.atoms)}


@dataclass(frozen=True)
class Trace:
    """A path from an initial state; when `loop_start` is set, the path then cycles forever."""

    steps: tuple[Step, ...]
    loop_start: int | None = None
    loop_label: str | None = None

    @property
    def is_lasso(self) -> bool:
        return self.loop_start is not None

    @property
    def states(self) -> tuple[Any, ...]:
        return tuple(s.state for s in self.steps)

    def __len__(self) -> int:
        return len(self.steps)

    def to_json(self) -> dict[str, Any]:
        """`{"steps": [{"label", "state", "atoms"}...], "loop_start", "loop_label"}`."""
        return {
            "steps": [s.to_json() for s in self.steps],
            "loop_start": self.loop_start,
            "loop_label": self.loop_label,
        }

    def format(self) -> str:
        """Readable text, TLC-like: numbered steps with label and atoms, "back to step k"."""
        lines: list[str] = []
        for i, step in enumerate(self.steps, start=1):
            how = "initial state" if step.label is None else f"via {step.label}"
            marker = "  <- loop starts here" if self.loop_start == i - 1 else ""
            lines.append(f"{i}: {how}{marker}")
            lines.append(f"   state: {step.text}")
            lines.append(f"   atoms: {', '.join(step.atoms) if step.atoms else '(none)'}")
        if self.loop_start is not None:
            lines.append(f"back to step {self.loop_start + 1} via {self.loop_label}")
        return "\n".join(lines)
