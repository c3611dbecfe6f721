"""Vacuity and sanity: names that name nothing are errors before any search (with "did you
mean"), and a property that holds only because part of it never mattered is reported as
holding vacuously (verdict ``vacuous``, exit 0)."""

from __future__ import annotations

import io
import json
from pathlib import Path

import pytest

from agentbox.errors import BadInput
from agentbox.verify.commands import check_command
from agentbox.verify.vacuity import AtomWatch, vacuity
from checker import ExplicitGraph, Result, Verdict, check, graph_from_json, parse


def run(*, ltl: str | None = None, as_json: bool = False, **kw: object) -> tuple[int, str]:
    out = io.StringIO()
    code = check_command(
        "models/grid",
        scenario="paper",
        ltl=ltl,
        as_json=as_json,
        progress=False,
        out=out,
        err=io.StringIO(),
        **kw,  # type: ignore[arg-type]
    )
    return code, out.getvalue()


@pytest.mark.parametrize(
    ("ltl", "message"),
    [
        (
            "preempts(safty, movement)",
            "safty is not a category of the agent (did you mean safety?)",
        ),
        ("preempts(nosuchcat, movement)", "the categories are: safety, health"),
        ("eventually(active(helth))", "(did you mean health?)"),
        (
            "eventually(selected(updateMapp))",
            "not a plan label of the agent (did you mean updateMap?)",
        ),
        ("never(colision)", "no atom colision (did you mean collision?)"),
        ("respond(collision, docked)", "(did you mean responds?); the patterns are: never"),
    ],
)
def test_a_name_that_names_nothing_is_bad_input(ltl: str, message: str) -> None:
    with pytest.raises(BadInput) as e:
        run(ltl=ltl)
    text = str(e.value)
    assert message in text
    assert text.startswith("--ltl: unknown atom")  # not "--ltl: ltl: ..."


def test_a_plan_named_p_n_is_known_too() -> None:
    code, _ = run(ltl="never(selected(p11) & collision)")
    assert code == 0


def test_the_names_are_checked_before_any_property_is_searched(tmp_path: Path) -> None:
    props = tmp_path / "x.props"
    props.write_text(
        "property fine\n  holds never(collision)\n\nproperty misspelt\n"
        "  holds preempts(safty, movement)\n",
        encoding="utf-8",
    )
    out = io.StringIO()
    with pytest.raises(BadInput, match=r"x\.props:4: misspelt: .*did you mean safety"):
        check_command(
            "models/grid",
            scenario="paper",
            props_file=str(props),
            every=True,
            progress=False,
            out=out,
            err=io.StringIO(),
        )
    assert out.getvalue() == ""  # no row: nothing was searched


def warnings_of(ltl: str, model: str = "models/grid") -> list[str]:
    err = io.StringIO()
    check_command(model, scenario="paper", ltl=ltl, progress=False, out=io.StringIO(), err=err)
    return [line for line in err.getvalue().splitlines() if line.startswith("warning:")]


@pytest.mark.parametrize(
    ("ltl", "says"),
    [
        ("never(believes(pedestrain(_)))", "names pedestrain/1 (did you mean pedestrian?)"),
        ("never(event(+!navigat(_)))", "names navigat/1 (did you mean navigate?)"),
        ("never(did(mve(_)))", "names mve/1 (did you mean move?)"),
        ("never(believes(collision))", "(collision is an atom of the world: test it without"),
    ],
)
def test_a_belief_goal_or_action_named_nowhere_is_warned_of_before_the_search(
    ltl: str, says: str
) -> None:
    (warning,) = warnings_of(ltl)
    assert warning.startswith(f"warning: ltl: {ltl[6:-1]}: nothing in the agent's program")
    assert says in warning


@pytest.mark.parametrize(
    "ltl",
    [
        "never(believes(pedestrian(up)))",  # a percept, mentioned in plans
        "never(believes(obstacle(_)))",  # a percept the model declares
        "always(desires(navigate(_)) -> true)",
        "never(did(move(_)))",
        "never(event(+!_))",  # a variable names nothing in particular
    ],
)
def test_names_the_program_or_the_world_gives_are_not_warned_of(ltl: str) -> None:
    assert warnings_of(ltl) == []


@pytest.mark.parametrize("model", ["models/grid", "models/car", "models/mail"])
def test_the_shipped_property_libraries_name_only_what_exists(model: str) -> None:
    err = io.StringIO()
    check_command(
        model,
        scenario="paper",
        every=True,
        progress=False,
        out=io.StringIO(),
        err=err,
        max_states=1,
    )
    assert "nothing in the agent's program" not in err.getvalue()


def test_an_antecedent_never_true_makes_the_property_hold_vacuously() -> None:
    """The grid's 792 states (the search without the stutter reduction, the default)."""
    code, text = run(ltl="responds(collision, at_destination)")
    assert code == 0
    row = next(line for line in text.splitlines() if line.startswith("ltl "))
    assert row.split()[1] == "vacuous"
    assert "1 property: 1 vacuous" in text
    assert (
        "warning: ltl holds vacuously: collision is never true in the 792 states explored, "
        "so at_destination plays no part" in text
    )


def test_vacuity_in_json() -> None:
    code, text = run(ltl="responds(collision, at_destination)", as_json=True)
    assert code == 0
    result = json.loads(text)["results"][0]
    assert result["verdict"] == "vacuous"
    assert "collision is never true" in result["vacuity"]
    code, text = run(ltl="never(collision)", as_json=True)
    result = json.loads(text)["results"][0]
    assert (result["verdict"], result["vacuity"]) == ("holds", None)


def test_the_library_properties_are_not_vacuous() -> None:
    code, text = run(every=True)
    assert code == 0
    assert "7 properties: 7 hold" in text and "vacuous" not in text


def _result(states: int = 10, verdict: Verdict = Verdict.HOLDS) -> Result:
    return Result(verdict=verdict, property="", states=states)


class _Seen(AtomWatch):
    """An AtomWatch that was told what was true and false, without a search."""

    def __init__(self, true: set[str], false: set[str], atoms: set[str]) -> None:
        self.atoms = sorted(atoms)
        self.true = true
        self.false = false


@pytest.mark.parametrize(
    ("formula", "true", "false", "vacuous_in"),
    [
        ("G !p", set(), {"p"}, None),  # never(p) holding is the property, not a vacuity
        ("G p", {"p"}, set(), None),
        ("G (p -> F q)", {"q"}, {"p", "q"}, "q"),  # p never true: q plays no part
        ("G !(a & b)", {"b"}, {"a", "b"}, "b"),  # preempts with a category never seen
        ("G !(a & b)", set(), {"a", "b"}, "a"),  # neither seen: either plays no part
        ("G (p -> F q)", {"p", "q"}, {"p"}, "p"),  # q always true: p plays no part
        ("G (p -> F q)", {"p", "q"}, {"p", "q"}, None),
        ("F p", {"p"}, {"p"}, None),
    ],
)
def test_which_literal_plays_no_part(
    formula: str, true: set[str], false: set[str], vacuous_in: str | None
) -> None:
    f = parse(formula)
    atoms = {a for a in "abpq" if a in formula}
    why = vacuity(f, _Seen(true, false, atoms), _result())
    if vacuous_in is None:
        assert why is None
    else:
        assert why is not None and why.endswith(f"so {vacuous_in} plays no part")
    assert vacuity(f, _Seen(true, false, atoms), _result(verdict=Verdict.VIOLATED)) is None


def _graph(doc: dict[str, object]) -> ExplicitGraph:
    return graph_from_json(doc)


def test_a_liveness_property_of_one_stuttering_state_holds_vacuously() -> None:
    graph = _graph({"initial": ["s"], "states": {"s": ["p"]}, "edges": []})
    watch = AtomWatch(graph, ["p"])
    f = parse("G F p")
    r = check(watch, ltl=f, progress=False)
    assert r.verdict is Verdict.HOLDS
    assert vacuity(f, watch, r) == (
        "the state space is a single state, repeated forever: nothing ever happens"
    )
    f = parse("G p")  # an invariant of one state is not vacuous
    assert vacuity(f, watch, check(watch, ltl=f, progress=False)) is None


def test_the_watch_records_atoms_over_the_explored_states() -> None:
    graph = _graph(
        {
            "initial": ["a"],
            "states": {"a": ["p"], "b": []},
            "edges": [["a", "b"], ["b", "a"]],
            "atoms": ["q"],
        }
    )
    watch = AtomWatch(graph, ["p", "q"])
    check(watch, ltl=parse("G (p | !q)"), progress=False)
    assert watch.never_true() == {"q"}
    assert watch.always_true() == set()
