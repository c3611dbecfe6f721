"""The model contract (agentbox.models, docs/models.md): the corridor example of the docs is run
and checked, model folders are self-contained (a copy elsewhere runs and checks), a class that
breaks the contract is refused in one line, and action arguments arrive as plain values."""

from __future__ import annotations

import io
import shutil
import subprocess
import sys
from collections.abc import Hashable, Sequence
from pathlib import Path
from typing import Any

import pytest

from agentbox.api import check
from agentbox.errors import BadInput
from agentbox.lang.ast import Struct
from agentbox.lang.parser import parse_literal
from agentbox.models import Action, Effect, Outcome, Proposition, WorldModel, contract_errors
from agentbox.runtime.models import ModelError, load_model, run_model
from agentbox.verify.commands import check_command
from agentbox.verify.world import WorldChecking

ROOT = Path(__file__).resolve().parents[2]
CORRIDOR = ROOT / "docs" / "examples" / "corridor"
GRID = ROOT / "models" / "grid"


def run(folder: Path, **options: object) -> tuple[int, str]:
    out, err = io.StringIO(), io.StringIO()
    status = run_model(folder, out=out, err=err, **options)  # type: ignore[arg-type]
    return status, out.getvalue() + err.getvalue()


# ---- the example of docs/models.md ----------------------------------------------------------------


def test_the_corridor_example_runs_to_the_end() -> None:
    status, text = run(CORRIDOR)
    assert status == 0, text
    assert "[corridor] reached the end at 4" in text
    lines = text.rstrip().splitlines()
    assert lines[-2] == "the robot reached the end"  # the model's Outcome, not generic words
    assert " R|. . ." in text  # drawn after each action: the door shut in round 1


@pytest.mark.parametrize("prop", ["reaches-the-end", "never-bumps", "stays-at-the-end"])
def test_the_corridor_example_holds_its_properties(prop: str) -> None:
    assert str(check(CORRIDOR, prop).result.verdict) == "holds"


def test_a_corridor_robot_that_ignores_the_door_bumps_into_it(tmp_path: Path) -> None:
    copy = tmp_path / "corridor"
    shutil.copytree(CORRIDOR, copy)
    agent = copy / "agent.asl"
    agent.write_text(
        "\n".join(line for line in agent.read_text().splitlines() if "door(closed)" not in line)
    )
    assert str(check(copy, "never-bumps").result.verdict) == "violated"
    assert str(check(copy, "reaches-the-end").result.verdict) == "holds"


def test_the_guide_shows_the_example_as_it_is() -> None:
    """docs/models.md quotes the corridor's agent plan for plan and its scenario's settings;
    what it quotes is what the folder holds, and its check gives the states the guide says."""
    guide = (ROOT / "docs" / "models.md").read_text(encoding="utf-8")
    agent = (CORRIDOR / "agent.asl").read_text(encoding="utf-8").splitlines()
    quoted = [line.strip() for line in guide.splitlines() if line.strip().startswith("+!reach")]
    quoted += [line.strip() for line in guide.splitlines() if line.strip().startswith("-!reach")]
    plans = [line for line in agent if line.startswith(("+!", "-!"))]
    assert sorted(quoted) == sorted(plans) and len(plans) == 4
    scenario = (CORRIDOR / "scenarios" / "door.toml").read_text(encoding="utf-8")
    for setting in ("length = 5", "door = 2", "shut = [1]", "closes = 2"):
        assert setting in guide and setting in scenario
    states = [check(CORRIDOR, p).result.states for p in ("reaches-the-end", "never-bumps")]
    assert f"({min(states)} to {max(states)} states)" in guide


def test_property_atoms_with_arguments_read_numbers() -> None:
    assert str(check(CORRIDOR, "eventually(at(3))").result.verdict) == "holds"
    assert str(check(CORRIDOR, "never(at(3))").result.verdict) == "violated"


# ---- self-contained folders -------------------------------------------------------------------------


def test_a_copied_grid_folder_runs_and_checks(tmp_path: Path) -> None:
    copy = tmp_path / "elsewhere" / "grid"
    shutil.copytree(GRID, copy)
    status, text = run(copy, scenario="mission", world=False)
    assert status == 0 and "mission complete" in text
    out = io.StringIO()
    code = check_command(
        str(copy), scenario="mission", properties=["no-collision"], progress=False, out=out
    )
    assert code == 0, out.getvalue()
    assert "holds" in out.getvalue()


def test_a_copy_under_another_name_finds_its_only_props_file(tmp_path: Path) -> None:
    copy = tmp_path / "hallway"
    shutil.copytree(CORRIDOR, copy)
    assert str(check(copy, "never-bumps").result.verdict) == "holds"


def test_no_world_and_its_deprecated_alias(tmp_path: Path) -> None:
    for flag in ("--no-world", "--no-grid"):
        r = subprocess.run(
            [sys.executable, "-m", "agentbox.cli", "run", str(CORRIDOR), flag],
            capture_output=True,
            text=True,
            timeout=60,
            cwd=tmp_path,
        )
        assert r.returncode == 0, r.stderr
        assert " R|" not in r.stdout and "the robot reached the end" in r.stdout


# ---- the contract, checked at load --------------------------------------------------------------------

COMPLETE = """
from agentbox.models import Effect, Outcome, WorldModel

class Tiny(WorldModel):
    default_scenario = "s"
    def load_scenario(self, path): return None
    def beliefs(self, scenario): return []
    def initial(self, scenario): return 0
    def percepts(self, scenario, world, agent): return ()
    def execute(self, scenario, world, agent, action): return Effect(world)
    def render(self, scenario, world, beliefs): return ""
    def describe(self, scenario, world): return ""
    def outcome(self, scenario, world): return Outcome(True, "done")
"""


def folder_with(tmp_path: Path, model: str) -> Path:
    folder = tmp_path / "tiny"
    folder.mkdir(exist_ok=True)
    (folder / "model.py").write_text(model, encoding="utf-8")
    return folder


def test_a_complete_model_loads(tmp_path: Path) -> None:
    assert isinstance(load_model(folder_with(tmp_path, COMPLETE)).world, WorldModel)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (
            ("    def percepts(self, scenario, world, agent): return ()\n", ""),
            r"model\.py: Tiny does not define percepts\(scenario, world, agent\)$",
        ),
        (
            ("def describe(self, scenario, world)", "def describe(self, world)"),
            r"Tiny\.describe takes \(world\); the contract has describe\(scenario, world\)$",
        ),
        (
            ('    default_scenario = "s"\n', ""),
            r"Tiny does not set default_scenario",
        ),
        (("class Tiny(WorldModel)", "class Tiny"), r"defines no model"),
    ],
)
def test_a_model_breaking_the_contract_is_refused_in_one_line(
    tmp_path: Path, change: tuple[str, str], message: str
) -> None:
    with pytest.raises(ModelError, match=message) as info:
        load_model(folder_with(tmp_path, COMPLETE.replace(*change)))
    assert "\n" not in str(info.value)


def test_two_models_need_a_model_attribute(tmp_path: Path) -> None:
    two = COMPLETE + "\nclass Other(Tiny):\n    pass\n"
    with pytest.raises(ModelError, match=r"several models \(Tiny, Other\)"):
        load_model(folder_with(tmp_path, two))
    assert type(load_model(folder_with(tmp_path, two + "MODEL = Other\n")).world).__name__ == (
        "Other"
    )


def test_a_bad_scenario_is_bad_input_with_the_models_message(tmp_path: Path) -> None:
    copy = tmp_path / "corridor"
    shutil.copytree(CORRIDOR, copy)
    (copy / "scenarios" / "broken.toml").write_text("length = 3\ndoor = 7\n")
    with pytest.raises(BadInput, match=r"broken\.toml: the door must be inside the corridor"):
        run(copy, scenario="broken")


def test_contract_errors_lists_every_missing_method() -> None:
    class Empty(WorldModel):
        pass

    errors = contract_errors(Empty)
    assert "Empty does not define load_scenario(path)" in errors
    assert "Empty does not define outcome(scenario, world)" in errors
    assert "Empty does not set default_scenario (the name of a file in scenarios/)" in errors


# ---- what a model sees --------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "name", "args"),
    [
        ("move(right)", "move", ("right",)),
        ("setSpeed(2.5)", "setSpeed", (2.5,)),
        ("steer(-1)", "steer", (-1,)),
        ('say("hello")', "say", ("hello",)),
        ("go([a, 1])", "go", (("a", 1),)),
        ("stop", "stop", ()),
    ],
)
def test_action_arguments_are_plain_values(text: str, name: str, args: tuple[object, ...]) -> None:
    action = Action.of(parse_literal(text, "<test>"))  # type: ignore[arg-type]
    assert (action.name, action.args) == (name, args)
    assert str(action.term) == str(parse_literal(text, "<test>"))


def test_a_structure_argument_stays_a_structure() -> None:
    action = Action.of(parse_literal("put(box(1, 2))", "<test>"))  # type: ignore[arg-type]
    (box,) = action.args
    assert box.functor == "box" and len(box.args) == 2


class Counter(WorldModel):
    """A world that counts up to 2 each round; a check may also reset it at 2."""

    default_scenario = "s"

    def load_scenario(self, path: Path) -> None:
        return None

    def beliefs(self, scenario: Any) -> list[Struct]:
        return []

    def initial(self, scenario: Any) -> int:
        return 0

    def percepts(self, scenario: Any, world: int, agent: str) -> list[Struct]:
        return []

    def execute(self, scenario: Any, world: int, agent: str, action: Action) -> Effect:
        return Effect(world, action.name == "ok")

    def advance(self, scenario: Any, world: int) -> int:
        return min(world + 1, 2)

    def disturbances(self, scenario: Any, world: int) -> list[tuple[str, Hashable]]:
        return [("reset", 0)] if world == 2 else []

    def propositions(self) -> dict[str, Proposition]:
        return {"above": Proposition(lambda s, w, n: w > n, "above N", ("N",))}

    def render(self, scenario: Any, world: int, beliefs: Sequence[Struct] | None) -> str:
        return str(world)

    def describe(self, scenario: Any, world: int) -> str:
        return f"count {world}"

    def outcome(self, scenario: Any, world: int) -> Outcome:
        return Outcome(True, "")


def test_the_checking_face_is_advance_then_the_disturbances() -> None:
    face = WorldChecking(Counter(), None)
    assert face.initial() == 0
    assert face.outcomes(0) == [("quiet", 1)]
    assert face.outcomes(1) == [("quiet", 2), ("reset", 0)]
    assert face.percepts(0, "a") == ()  # a tuple, so the checker can compare percepts
    assert face.execute(0, "a", parse_literal("ok", "<t>")) == (0, True)  # type: ignore[arg-type]
    above = face.proposition("above", ("1",))
    assert above is not None and above(2) and not above(1)
    assert face.proposition("above", ()) is None  # the wrong number of arguments: unknown
    assert face.propositions() == ["above(N)"]
    assert face.describe(2) == "count 2"


# ---- messages from outside the agents (a user interface) ---------------------------------------------

BELL = """
from agentbox.lang.parser import parse_literal
from agentbox.models import Effect, Incoming, Outcome, WorldModel

class Bell(WorldModel):
    '''A user who rings once, in the round the world is 2.'''
    default_scenario = "s"
    def load_scenario(self, path): return None
    def beliefs(self, scenario): return []
    def initial(self, scenario): return 0
    def percepts(self, scenario, world, agent): return ()
    def advance(self, scenario, world): return min(world + 1, 4)
    def messages(self, scenario, world, agent):
        return (Incoming("user", "PERFORMATIVE", parse_literal("ring(1)")),) if world == 2 else ()
    def execute(self, scenario, world, agent, action): return Effect(world)
    def render(self, scenario, world, beliefs): return ""
    def describe(self, scenario, world): return str(world)
    def outcome(self, scenario, world): return Outcome(True, "done")
"""

BELL_AGENT = """
+!ring(N)[source(S)] : rang <- +twice.
+!ring(N)[source(S)] <- .print("rang ", N, " for ", S); +rang.
"""


def bell(tmp_path: Path, performative: str = "achieve") -> Path:
    folder = tmp_path / "bell"
    (folder / "scenarios").mkdir(parents=True)
    (folder / "scenarios" / "s.toml").write_text("", encoding="utf-8")
    (folder / "model.py").write_text(BELL.replace("PERFORMATIVE", performative), encoding="utf-8")
    (folder / "agent.asl").write_text(BELL_AGENT, encoding="utf-8")
    return folder


@pytest.mark.parametrize("asynchronous", [False, True])
def test_a_models_message_is_delivered_once(tmp_path: Path, asynchronous: bool) -> None:
    status, text = run(bell(tmp_path), world=False, asynchronous=asynchronous, max_cycles=200)
    assert status == 0, text
    assert text.count("[bell] rang 1 for user") == 1, text


def test_a_check_delivers_a_models_message_once(tmp_path: Path) -> None:
    folder = bell(tmp_path)
    assert str(check(folder, "eventually(added(rang))").result.verdict) == "holds"
    assert str(check(folder, "never(added(twice))").result.verdict) == "holds"


def test_a_message_a_model_may_not_send_is_refused_in_one_line(tmp_path: Path) -> None:
    folder = bell(tmp_path, "askOne")
    status, text = run(folder, world=False)
    assert status == 1
    assert "messages() gave the performative 'askOne'" in text, text
    assert "Traceback" not in text
    done = subprocess.run(
        [sys.executable, "-m", "agentbox.cli", "check", str(folder), "--ltl", "F added(rang)"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert done.returncode == 1, done.stdout + done.stderr
    assert "the model failed in messages(" in done.stderr, done.stderr
    assert "Traceback" not in done.stderr


def test_a_model_failing_in_messages_ends_the_run_in_one_line(tmp_path: Path) -> None:
    folder = bell(tmp_path)
    model = folder / "model.py"
    text = model.read_text()
    old = "    def messages(self, scenario, world, agent):\n"
    assert old in text
    model.write_text(text.replace(old, old + "        assert world < 3, 'no world 3'\n"))
    status, out = run(folder, world=False)
    assert status == 1
    assert "AssertionError: no world 3" in out, out
    assert "Traceback" not in out
