"""Each atom of the property language, on a small agent in a small world."""

from __future__ import annotations

from collections.abc import Callable, Hashable, Sequence

import pytest

from agentbox.lang.ast import Number, Struct
from agentbox.lang.parser import parse_program
from agentbox.semantics.loader import load_agent
from agentbox.semantics.selection import JasonSelection, PrioritySelection, Selection
from agentbox.semantics.state import Message
from agentbox.verify.atoms import features
from agentbox.verify.properties import expand
from agentbox.verify.system import AgentSystem
from checker import UnknownAtom, check, parse
from checker.ltl.syntax import atoms as formula_atoms


class Meter:
    """A level from 0 to 3 that the environment may raise by one at any round, four times in
    all; the agent's ``reset`` sets it to 0, ``work`` succeeds, ``break`` fails. A world is
    (level, rises left)."""

    def initial(self) -> tuple[int, int]:
        return (0, 4)

    def outcomes(self, world: Hashable) -> Sequence[tuple[str, Hashable]]:
        level, left = world  # type: ignore[misc]
        out: list[tuple[str, Hashable]] = [("quiet", world)]
        if level < 3 and left:
            out.append(("rise", (level + 1, left - 1)))
        return out

    def percepts(self, world: Hashable, agent: str) -> Sequence[Struct]:
        return (Struct("level", (Number(world[0]),)),)  # type: ignore[index]

    def messages(self, world: Hashable, agent: str) -> tuple[Message, ...]:
        return ()

    def execute(self, world: Hashable, agent: str, action: Struct) -> tuple[Hashable, bool]:
        if action.functor == "reset":
            return (0, world[1]), True  # type: ignore[index]
        return world, action.functor == "work"

    def proposition(self, name: str, args: tuple[str, ...]) -> Callable[[Hashable], bool] | None:
        if name == "high" and not args:
            return lambda w: w[0] >= 2  # type: ignore[index,no-any-return]
        return None

    def propositions(self) -> list[str]:
        return ["high"]

    def render(self, world: Hashable, beliefs: Sequence[Struct] | None = None) -> str:
        return f"level {world}"

    def describe(self, world: Hashable) -> str:
        return f"level {world}"


AGENT = """
safety(level). mission(job).
!job.
+!job <- +busy; work; -busy; !job.
@calm +level(_) : true <- true.
@alarm[atomic] +level(N) : N >= 2 <- reset.
"""


def verdict(formula: str, src: str = AGENT, selection: Selection | None = None) -> str:
    ltl = expand(formula)
    f = parse(ltl)
    state = load_agent(parse_program(src, "<meter>"), "meter")
    system = AgentSystem(
        state, Meter(), selection or PrioritySelection(), record=features(sorted(formula_atoms(f)))
    )
    return str(check(system, ltl=f, progress=False).verdict)


def test_believes_is_a_query_of_beliefs_and_rules() -> None:
    assert verdict("eventually(believes(busy))") == "holds"
    assert verdict("eventually(believes(level(_)))") == "holds"
    assert verdict("always(believes(level(3)) -> high)") == "holds"
    assert verdict("never(believes(level(2)))") == "violated"  # the world may rise to 2
    assert verdict("never(believes(level(3)))") == "holds"  # and the alarm resets it at once


def test_desires_and_intends() -> None:
    # at the start the goal is an event, desired but not yet intended
    assert verdict("desires(job) & !intends(job)") == "holds"
    assert verdict("eventually(always(intends(job)))") == "holds"
    assert verdict("always(believes(busy) -> intends(job))") == "holds"


def test_event_is_a_pending_trigger() -> None:
    assert verdict("event(+!job)") == "holds"
    assert verdict("never(event(+!job))") == "violated"
    # as in Jason 3, a belief change in a body is an event even without a plan for it; the
    # intention waits on it until the next cycle discards it
    assert verdict("never(event(-busy))") == "violated"
    assert verdict("never(event(+level(3)))") == "holds"


def test_did_and_selected_and_category_describe_the_last_step() -> None:
    assert verdict("eventually(did(work))") == "holds"
    assert verdict("always(did(reset) -> selected(alarm))") == "holds"
    assert verdict("always(selected(alarm) -> category(safety))") == "holds"
    assert verdict("eventually(did(reset))") == "violated"  # the world may stay quiet
    assert verdict("eventually(category(mission))") == "holds"


def test_began_and_acted_see_the_categories_around_an_action() -> None:
    assert verdict("preempts(safety, mission)") == "holds"
    # without [atomic] the job's work may be done while the alarm intention is there
    unsafe = AGENT.replace("@alarm[atomic]", "@alarm")
    assert verdict("preempts(safety, mission)", unsafe) == "violated"


def test_added_and_removed_are_the_last_steps_belief_changes() -> None:
    assert verdict("responds(added(busy), removed(busy))") == "holds"
    assert verdict("always(removed(busy) -> !believes(busy))") == "holds"


def test_default_over_specific_sees_what_the_option_selection_did() -> None:
    assert verdict("never(default_over_specific)") == "holds"
    assert verdict("never(default_over_specific)", selection=JasonSelection()) == "violated"


def test_dropped_sees_an_unhandled_failure() -> None:
    failing = AGENT.replace("work; -busy", "break; -busy")
    assert verdict("never(dropped)") == "holds"
    assert verdict("eventually(dropped)", failing) == "holds"


def test_model_propositions_come_from_the_checking_model() -> None:
    assert verdict("always(high -> believes(level(2)) | believes(level(3)))") == "holds"
    # the reset acts on the world at the end of the step; the agent perceives it at the next
    assert verdict("always(believes(level(2)) -> high)") == "violated"
    assert verdict("responds(high, !high)") == "holds"


@pytest.mark.parametrize(
    ("formula", "message"),
    [
        ("nonsense", "the atoms are:"),
        ("did(move(,))", "not an AgentSpeak term"),
        ("event(pedestrian)", "event takes a trigger"),
        ("category(a, b)", "it takes 1 argument"),
        ("dropped(x)", "it takes 0 arguments"),
    ],
)
def test_unknown_or_malformed_atoms_are_reported(formula: str, message: str) -> None:
    state = load_agent(parse_program(AGENT, "<meter>"), "meter")
    system = AgentSystem(
        state,
        Meter(),
        PrioritySelection(),
        record=set(features([formula])) | {"actions", "category"},
    )
    with pytest.raises(UnknownAtom, match=message):
        system.evaluator(formula)


def test_an_atom_needing_an_unrecorded_feature_is_refused() -> None:
    state = load_agent(parse_program(AGENT, "<meter>"), "meter")
    system = AgentSystem(state, Meter(), PrioritySelection())
    with pytest.raises(UnknownAtom, match="without recording actions"):
        system.evaluator("did(work)")


def test_recording_only_what_the_property_needs_keeps_the_state_space_small() -> None:
    state = load_agent(parse_program(AGENT, "<meter>"), "meter")
    plain = check(AgentSystem(state, Meter(), PrioritySelection()), progress=False).states
    everything = check(
        AgentSystem(
            state, Meter(), PrioritySelection(), record={"actions", "plan", "began", "beliefs"}
        ),
        progress=False,
    ).states
    assert plain < everything
