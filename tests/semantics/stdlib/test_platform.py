"""The platform actions Jason's own test suite uses (issue 21): ``.log``, ``.at``,
``.nano_time``, ``.list_files``, ``.create_agent``, ``.kill_agent`` (jason/stdlib/{log,at,
nano_time,list_files,create_agent,kill_agent}.java), name-space properties and
``.relevant_rules`` (namespace_set_prop.java, namespace_get_prop.java, relevant_rules.java),
``.plan_label`` both ways (plan_label.java) and plan-term patterns as ``.relevant_plans``
gives them (relevant_plans.java: ``makeVarsAnnon``)."""

from __future__ import annotations

import io
from pathlib import Path

import pytest

from agentbox.runtime import Agent, Runner, RunOptions
from agentbox.runtime.platform import attach_platform
from agentbox.semantics.stdlib.namespaces import java_hash_order
from agentbox.semantics.stdlib.platform import at_delay
from tests.semantics.stdlib.helpers import body


def test_log_shows_info_and_up_as_lines() -> None:
    """log.java: the logger's level; the console shows INFO and above."""
    r = body(
        '.log(info, "a", 1); .log(fine, "hidden"); .log(severe, x, " ", "y"); .log(warning, w)'
    )
    assert r.outputs == ["a1", "x y", "w"]


def test_log_first_argument_must_be_an_atom() -> None:
    assert body('.log("info", a)').failures == ["wrong_arguments"]


@pytest.mark.parametrize(
    ("text", "ms"),
    [("now +500 ms", 500), ("now +2 s", 2000), ("now +3", 3), ("now +1 minute", 60_000)],
)
def test_at_delays(text: str, ms: int) -> None:
    """at.java's reading of the time: ``now +N`` with a unit (ms when none)."""
    assert at_delay(text) == ms


def test_at_adds_the_event_when_the_clock_comes() -> None:
    """at.java schedules the event; here on the logical clock, so it is reproducible."""
    r = body(
        '.nano_time(T0); .at("now +2 s", {+!later(T0)}); .print(scheduled)',
        "+!later(T0) <- .nano_time(T1); .print((T1 - T0) div 1000000).",
    )
    assert r.outputs[0] == "scheduled"
    assert int(r.outputs[1]) >= 2000


def test_at_timer_is_no_intention() -> None:
    r = body('.at("now +100 ms", {+!later}); .count(.intention(_, _), N); .print(N)', "+!later.")
    assert r.outputs == ["1"]  # only the running one


def test_at_rejects_other_times() -> None:
    assert body('.at("tomorrow", {+!x})').failures == ["internal_action"]


def test_list_files_recursively_as_java_writes_paths(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """list_files.java: every file under the folder whose name matches, as File.getPath."""
    (tmp_path / "d" / "sub").mkdir(parents=True)
    (tmp_path / "d" / "a.asl").write_text("")
    (tmp_path / "d" / "b.txt").write_text("")
    (tmp_path / "d" / "sub" / "c.asl").write_text("")
    monkeypatch.chdir(tmp_path)
    r = body(
        '.list_files("./d", ".*.asl", L); .print(L); .list_files("./d", A); .length(A, N); .print(N)'
    )
    assert r.outputs == ['["./d/a.asl","./d/sub/c.asl"]', "3"]


def _system(tmp_path: Path, main: str, files: dict[str, str]) -> tuple[list[str], list[str]]:
    for name, text in files.items():
        (tmp_path / name).write_text(text)
    agent = Agent.from_source(main, "boss")
    out, err = io.StringIO(), io.StringIO()
    runner = Runner([agent], None, RunOptions(max_cycles=500), out, err)
    attach_platform(runner, [str(tmp_path)])
    runner.run()
    return out.getvalue().splitlines(), err.getvalue().splitlines()


def test_create_agent_starts_an_agent_others_can_talk_to(tmp_path: Path) -> None:
    """create_agent.java + LocalRuntimeServices.createAgent: found on the source path, its
    name made unique, started at once."""
    out, _ = _system(
        tmp_path,
        '!g. +!g <- .create_agent(w, "worker.asl"); .create_agent(w, "worker.asl"); '
        ".send(w_1, achieve, hi).",
        {"worker.asl": "!start. +!start <- .my_name(N); .print(N). +!hi <- .print(hello)."},
    )
    assert "[w] w" in out and "[w_1] w_1" in out and "[w_1] hello" in out


def test_create_agent_binds_a_variable_to_the_name(tmp_path: Path) -> None:
    out, _ = _system(
        tmp_path, '!g. +!g <- .create_agent(Ag, "worker.asl"); .print(Ag).', {"worker.asl": ""}
    )
    assert out == ["[boss] ag"]


def test_kill_agent_removes_it(tmp_path: Path) -> None:
    """kill_agent.java: the agent stops and leaves; messages to it fail."""
    out, _ = _system(
        tmp_path,
        '!g. +!g <- .create_agent(w, "worker.asl"); .kill_agent(w); .send(w, tell, x).\n'
        "-!g[error(E)] <- .print(E).",
        {"worker.asl": "+!never."},
    )
    assert out == ["[boss] receiver_not_found"]


def test_create_agent_needs_a_multi_agent_run() -> None:
    assert body('.create_agent(w, "w.asl")').failures == ["internal_action"]


def test_namespace_properties() -> None:
    """namespace_set_prop.java / namespace_get_prop.java; keys in Java's HashMap order."""
    r = body(
        '.namespace_set_prop(family, uri, "u"); .namespace_set_prop(family, size, 4); '
        ".namespace_set_prop(family, root, bob); .namespace_get_prop(family, uri, U); .print(U); "
        ".namespace_get_prop(family, kk, K, k1); .print(K); "
        ".findall(X, .namespace_get_prop(family, X), L); .print(L); "
        ".findall([X2,V], .namespace_get_prop(family, X2, V), L2); .print(L2)"
    )
    assert r.outputs == ["u", "k1", "[uri,root,size]", '[[uri,"u"],[root,bob],[size,4]]']


def test_java_hash_order() -> None:
    assert java_hash_order(["uri", "size", "root"]) == ["uri", "root", "size"]


def test_relevant_rules_and_adding_a_rule() -> None:
    """relevant_rules.java; ``+{ h :- b }`` adds a rule (Jason's parser reads it as a belief)."""
    r = body(
        ".relevant_rules(p(_,_), L0); .length(L0, N0); +{ p(X,Y) :- Y = X + 1 }; "
        ".relevant_rules(p(_,_), L1); .length(L1, N1); ?p(10, Y1); .print(N0, N1, Y1)"
    )
    assert r.outputs == ["0111"]


def test_plan_label_both_ways() -> None:
    """plan_label.java: a label gives its plan, a plan term its label."""
    r = body(
        ".add_plan({ @l2 +!p2 : true <- +p2 }); .plan_label({ @l2[source(self)] +!p2 <- +p2 }, L); "
        ".print(L); .plan_label(P, l2); .print(P)"
    )
    assert r.outputs[0] == "l2[source(self)]"
    assert r.outputs[1].startswith("{ @l2[source(self)] +!p2")


def test_relevant_plans_match_a_plan_pattern_apart() -> None:
    """relevant_plans.java makes the plans' variables anonymous: a plan that mentions ``P``
    matched against ``P = {@L +!T : C <- B}`` does not make a cyclic term."""
    r = body(
        '.relevant_plans({+!h(_)}, [P]); P = {@L +!T : C <- B}; .print(L, ";", T, ";", C)',
        "@l +!h(P) : P > 1 <- .print(P).",
    )
    assert r.outputs == ['l[source(self),url("test.asl")];h(_0P);(_0P > 1)']


def test_a_variable_with_annotations_queries_every_belief() -> None:
    """A VarTerm is a literal in Jason: ``_[source(a)]`` is any belief from ``a``."""
    r = body(
        ".count(_[source(a)], N); .abolish(_[source(a)]); .count(_[source(a)], M); .print(N, M)",
        "x[source(a)]. y(1)[source(a)]. z.",
    )
    assert r.outputs == ["20"]


def test_namespace_properties_keep_the_agent_state_hashable() -> None:
    """A check hashes agent states: the properties table must be immutable data."""
    r = body('.namespace_set_prop(family, uri, "u"); .namespace_set_prop(family, uri, "v")')
    assert r.failures == []
    hash(r.final)
