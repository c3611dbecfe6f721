"""The reasoning profile (``agentbox run --profile``, paper §5.3 Fig. 24): per agent, the time
its reasoning cycles spent sensing (asking the environment for percepts, belief update,
messages), deliberating (selecting an event and a plan) and acting (running a step of an
intention, and the environment executing its actions); a summary table and an SVG plot of
the three shares per agent, written by hand (no plotting dependency).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from html import escape

__all__ = ["PHASES", "Profile"]

PHASES = ("sensing", "deliberating", "acting")
_COLOURS = ("#4c78a8", "#f58518", "#54a24b")


@dataclass
class _Sums:
    cycles: int = 0
    times: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])  # seconds per phase


class Profile:
    """Times per agent and phase, in seconds; ``times(agent)`` is the list a cycle adds to."""

    def __init__(self, title: str = "") -> None:
        self.title = title
        self._agents: dict[str, _Sums] = {}

    def _sums(self, agent: str) -> _Sums:
        s = self._agents.get(agent)
        if s is None:
            s = self._agents[agent] = _Sums()
        return s

    def times(self, agent: str) -> list[float]:
        """The three sums a profiled cycle of ``agent`` adds to (one cycle counted)."""
        s = self._sums(agent)
        s.cycles += 1
        return s.times

    def add(self, agent: str, phase: int, seconds: float) -> None:
        """Time spent outside the cycle (the environment's percepts or actions)."""
        self._sums(agent).times[phase] += seconds

    def rows(self) -> list[tuple[str, int, tuple[float, float, float]]]:
        """(agent, cycles, seconds per phase), in the order the agents first ran."""
        return [
            (a, s.cycles, (s.times[0], s.times[1], s.times[2])) for a, s in self._agents.items()
        ]

    def table(self) -> str:
        """The summary: per agent, cycles, microseconds per cycle in each phase and shares."""
        head = f"{'agent':<14} {'cycles':>7}" + "".join(f" {p + ' us':>16}" for p in PHASES)
        lines = [head + f" {'shares (sense/delib/act)':>26}"]
        for agent, cycles, times in self.rows():
            total = sum(times) or 1.0
            per = "".join(f" {t / max(cycles, 1) * 1e6:>16.1f}" for t in times)
            shares = "/".join(f"{t / total:.0%}" for t in times)
            lines.append(f"{agent:<14} {cycles:>7}{per} {shares:>26}")
        return "\n".join(lines) + "\n"

    def svg(self) -> str:
        """A stacked bar per agent: the shares of sensing, deliberating and acting."""
        rows = self.rows()
        width, left, bar, gap, top = 640, 120, 26, 14, 56
        plot = width - left - 20
        height = top + len(rows) * (bar + gap) + 40
        out = [
            f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
            f'font-family="sans-serif" font-size="12">',
            f'<text x="{left}" y="20" font-size="14">'
            f"{escape(self.title or 'reasoning profile')}: share of cycle time</text>",
        ]
        for k, (phase, colour) in enumerate(zip(PHASES, _COLOURS, strict=True)):
            lx = left + k * 150
            out.append(f'<rect x="{lx}" y="30" width="12" height="12" fill="{colour}"/>')
            out.append(f'<text x="{lx + 16}" y="40">{phase}</text>')
        for r, (agent, cycles, times) in enumerate(rows):
            y = top + r * (bar + gap)
            total = sum(times) or 1.0
            out.append(
                f'<text x="{left - 6}" y="{y + bar / 2 + 4}" text-anchor="end">'
                f"{escape(agent)} ({cycles})</text>"
            )
            x = float(left)
            for t, colour in zip(times, _COLOURS, strict=True):
                w = plot * t / total
                out.append(
                    f'<rect x="{x:.1f}" y="{y}" width="{w:.1f}" height="{bar}" fill="{colour}">'
                    f"<title>{t / total:.1%}</title></rect>"
                )
                if w > 34:
                    out.append(
                        f'<text x="{x + w / 2:.1f}" y="{y + bar / 2 + 4}" fill="white" '
                        f'text-anchor="middle">{t / total:.0%}</text>'
                    )
                x += w
        axis = top + len(rows) * (bar + gap)
        for pct in (0, 25, 50, 75, 100):
            tx = left + plot * pct / 100
            out.append(f'<text x="{tx:.1f}" y="{axis + 14}" text-anchor="middle">{pct}%</text>')
        out.append("</svg>")
        return "\n".join(out) + "\n"
