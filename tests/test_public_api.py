"""The public API: ``from agentbox import ...``, and a project's own internal actions registered
without touching the package (the analogue of Jason's user internal actions, Java classes on
the classpath: ``jason-interpreter/src/main/java/jason/asSemantics/Agent.java``, ``getIA``)."""

from __future__ import annotations

import io
from collections.abc import Iterator
from pathlib import Path

import pytest

import agentbox
from agentbox import api
from agentbox.errors import BadInput
from agentbox.lang.ast import Program
from agentbox.runtime.models import ModelError, load_model
from agentbox.runtime.project import ProjectError, load_project
from agentbox.runtime.runner import Runner
from agentbox.semantics import registry

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture
def clean_registry() -> Iterator[None]:
    """Actions a test registers do not outlive it."""
    query, body, functions = (
        dict(registry.QUERY_ACTIONS),
        dict(registry.BODY_ACTIONS),
        dict(registry.FUNCTIONS),
    )
    yield
    registry.QUERY_ACTIONS.clear()
    registry.QUERY_ACTIONS.update(query)
    registry.BODY_ACTIONS.clear()
    registry.BODY_ACTIONS.update(body)
    registry.FUNCTIONS.clear()
    registry.FUNCTIONS.update(functions)


def test_the_api_names_import_from_the_package() -> None:
    from agentbox import body_action, check, internal_action, load_agent, parse, run

    assert callable(body_action) and callable(internal_action)
    assert callable(parse) and callable(load_agent) and callable(run) and callable(check)
    assert set(agentbox.__all__) >= {
        "internal_action",
        "body_action",
        "parse",
        "load_agent",
        "run",
        "check",
    }
    with pytest.raises(AttributeError):
        _ = agentbox.no_such_name
    assert set(agentbox.__all__) - {"__version__"} == set(api.__all__), (
        "the lazy names are the API's"
    )


def test_parse_load_agent_and_run() -> None:
    program = agentbox.parse("!hi. +!hi <- .print(hello); .print(bye).")
    assert isinstance(program, Program)
    out = io.StringIO()
    result = agentbox.run(agentbox.load_agent(program, "bob"), out=out)
    assert result.reason == "idle" and not result.failed
    assert out.getvalue() == "[bob] hello\n[bob] bye\n"


def test_load_agent_from_a_file_is_named_after_it(tmp_path: Path) -> None:
    path = tmp_path / "alice.asl"
    path.write_text("!g. +!g <- .my_name(N); .print(N).", encoding="utf-8")
    agent = agentbox.load_agent(path, selection="jason")
    assert agent.name == "alice" and agent.selection.name == "jason"
    out = io.StringIO()
    agentbox.run([agent], out=out)
    assert out.getvalue() == "[alice] alice\n"


def test_check_a_formula_and_a_named_property_of_a_model() -> None:
    grid = ROOT / "models" / "grid"
    v = agentbox.check(grid, "never(collision)")
    assert str(v.result.verdict) == "holds"
    named = agentbox.check(grid, "no-collision")
    assert named.property.name == "no-collision"
    assert named.result.states == v.result.states
    with pytest.raises(BadInput):
        agentbox.check(grid, "never(did(a, b))")


def test_the_registry_docstring_example_runs(clean_registry: None) -> None:
    from agentbox import internal_action
    from agentbox.lang.ast import Number
    from agentbox.semantics.terms import unify

    @internal_action("nav.range")
    def nav_range(args, subst, query):  # type: ignore[no-untyped-def]
        for n in (1, 2):
            s = unify(args[0], Number(n), subst)
            if s is not None:
                yield s

    out = io.StringIO()
    agent = agentbox.load_agent("!g. +!g <- .findall(X, nav.range(X), L); .print(L).", "a")
    agentbox.run(agent, out=out)
    assert out.getvalue() == "[a] [1,2]\n"


ACTIONS = """
from agentbox import body_action
from agentbox.lang.printer import format_term

@body_action("shop.beep")
def beep(call):
    call.output("beep " + format_term(call.args[0]))
    return True
"""


def test_a_mas2j_project_registers_its_actions_py(tmp_path: Path, clean_registry: None) -> None:
    (tmp_path / "actions.py").write_text(ACTIONS, encoding="utf-8")
    (tmp_path / "bob.asl").write_text("!g. +!g <- shop.beep(1).", encoding="utf-8")
    (tmp_path / "shop.mas2j").write_text("MAS shop { agents: bob; }", encoding="utf-8")
    project = load_project([str(tmp_path / "shop.mas2j")])
    out = io.StringIO()
    result = Runner(project.agents, project.env, out=out, err=io.StringIO()).run()
    assert out.getvalue() == "[bob] beep 1\n" and not result.failed


def test_a_broken_actions_py_is_reported_in_one_line(tmp_path: Path) -> None:
    (tmp_path / "actions.py").write_text("raise RuntimeError('nope')\n", encoding="utf-8")
    (tmp_path / "bob.asl").write_text("!g. +!g <- true.", encoding="utf-8")
    (tmp_path / "shop.mas2j").write_text("MAS shop { agents: bob; }", encoding="utf-8")
    with pytest.raises(ProjectError, match=r"actions\.py: RuntimeError: nope"):
        load_project([str(tmp_path / "shop.mas2j")])


MINIMAL_MODEL = """
from agentbox.models import Effect, Outcome, WorldModel

class Shop(WorldModel):
    default_scenario = "none"
    def load_scenario(self, path): return None
    def beliefs(self, scenario): return []
    def initial(self, scenario): return 0
    def percepts(self, scenario, world, agent): return ()
    def execute(self, scenario, world, agent, action): return Effect(world)
    def render(self, scenario, world, beliefs): return ""
    def describe(self, scenario, world): return ""
    def outcome(self, scenario, world): return Outcome(True, "done")
"""


def test_a_model_folder_registers_its_actions_py(tmp_path: Path, clean_registry: None) -> None:
    folder = tmp_path / "shop"
    folder.mkdir()
    (folder / "actions.py").write_text(ACTIONS, encoding="utf-8")
    (folder / "model.py").write_text(MINIMAL_MODEL, encoding="utf-8")
    load_model(folder)
    assert "shop.beep" in registry.BODY_ACTIONS
    (folder / "actions.py").write_text("import no_such_module\n", encoding="utf-8")
    with pytest.raises(ModelError, match=r"actions\.py"):
        load_model(folder)
