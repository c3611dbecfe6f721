"""Counterexamples read as the run: formulas with the intention's bindings applied, plans with
the unifier that chose them, belief changes as +b / -b, quiet deliberation folded in text
(every step kept in JSON)."""

from __future__ import annotations

import io
import json
from typing import Any

from agentbox.verify.commands import check_command
from agentbox.verify.explain import format_steps


def no_collision(*, as_json: bool = False) -> str:
    out = io.StringIO()
    code = check_command(
        "models/grid",
        scenario="paper",
        properties=["no-collision"],
        selection="jason",
        as_json=as_json,
        world=False,
        progress=False,
        out=out,
        err=io.StringIO(),
    )
    assert code == 1
    return out.getvalue()


def test_formulas_show_the_intentions_bindings() -> None:
    text = no_collision()
    assert "intention  0: !navigate(d)" in text
    assert "intention  0: ?a_star(a,d,Solution,Cost)" in text  # what is still unbound stays so
    assert "intention  0: !waypoint(b)" in text  # the for loop's binding
    assert "intention  0: move(right)" in text
    assert "Direction)" not in text and "Destination)" not in text
    # a loop shows the list it runs over: the route A* planned, through the unseen obstacle c
    route = "[op(initial,a),op(right,b),op(right,c),op(right,d)]"
    assert f"intention  0: for (.member(op(Action,Next),{route})) {{" in text


def test_plans_show_the_unifier_that_chose_them() -> None:
    text = no_collision()
    assert "plan       p4 (agentbox/box/navigation.asl:13) with Destination=d, Current=a" in text
    assert "plan       p11 (models/grid/agent.asl:42) with Next=b, Current=a, Direction=right" in (
        text
    )


def test_belief_changes_and_unplanned_events() -> None:
    text = no_collision()
    assert "  beliefs    +mission(navigate,[d])\n" in text
    assert "event      +mission(navigate,[d])[source(self)] [mission], no applicable plan" in text


def test_json_keeps_the_bindings_and_the_unifier() -> None:
    doc = json.loads(no_collision(as_json=True))["results"][0]["counterexample"]
    last = doc["steps"][-1]
    assert last["formula"] == "move(Direction)"  # as written
    assert last["formula_bound"] == "move(right)"
    assert last["unifier"] == {"Next": "b", "Current": "a", "Direction": "right"}
    # the intentions of the mind after the step, with each means' bindings beside the text
    stack = last["mind"]["intentions"][0]["stack"]
    assert [(f["next"], f.get("next_bound")) for f in stack] == [
        ("move(Direction)", "move(right)"),
        ("!waypoint(Next)", "!waypoint(b)"),
        ("!navigate(Destination)", "!navigate(d)"),
    ]


def _step(index: int, **changes: Any) -> dict[str, Any]:
    rec: dict[str, Any] = {
        "index": index,
        "environment": "quiet",
        "percepts_added": [],
        "percepts_removed": [],
        "event": None,
        "plan": None,
        "intention": 0,
        "formula": "!g",
        "actions": [],
        "beliefs_added": [],
        "beliefs_removed": [],
        "messages_sent": [],
        "outputs": [],
        "failures": [],
        "atoms": [],
    }
    rec.update(changes)
    return rec


def test_long_runs_of_deliberation_fold_into_one_line() -> None:
    steps = [_step(0, intention=None, environment=None)]
    steps += [_step(i) for i in range(1, 6)]
    steps += [_step(6, actions=["move(up)"], atoms=["collision"])]
    doc = {"steps": steps, "loop_start": None}
    text = format_steps(doc)
    # step 1 shows the environment's first outcome, then 2-5 only deliberate
    assert "… 4 reasoning cycles without actions (steps 2–5)" in text
    assert "step 1" in text and "step 3" not in text and "step 6" in text
    full = format_steps(doc, fold=False)
    assert "step 3" in full and "reasoning cycles" not in full


def test_short_runs_the_loop_start_and_changes_are_not_folded() -> None:
    steps = [_step(0, intention=None, environment=None), _step(1), _step(2)]
    steps += [_step(3, environment="rain"), _step(4), _step(5), _step(6)]
    steps += [_step(7, actions=["a"])]
    doc = {"steps": steps, "loop_start": 5}
    text = format_steps(doc)
    # 1-2: too short; 3: the environment changed; 4: alone before the loop; 5-6: the loop
    # starts at 5 and 6 alone
    assert "reasoning cycles" not in text
    steps = [_step(0, intention=None, environment=None)] + [_step(i) for i in range(1, 10)]
    text = format_steps({"steps": steps, "loop_start": 5})
    assert "… 3 reasoning cycles without actions (steps 2–4)" in text
    assert "step 5: environment quiet   <- the loop starts here" in text
    assert "… 3 reasoning cycles without actions (steps 6–8)" in text
    assert "step 9" in text  # the last step is shown
