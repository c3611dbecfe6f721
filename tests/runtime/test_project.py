"""Reading Jason ``.mas2j`` projects and loading what ``agentbox run`` runs."""

from __future__ import annotations

from pathlib import Path

import pytest

from agentbox.lang.errors import AgentSpeakSyntaxError
from agentbox.lang.printer import print_trigger
from agentbox.runtime import AcceptEnvironment, NoEnvironment
from agentbox.runtime.mas2j import AgentDecl, Mas2jError, parse_mas2j
from agentbox.runtime.project import ProjectError, load_project


def write(folder: Path, name: str, text: str) -> Path:
    path = folder / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return path


FULL = """/* a project with every section */
MAS full_house {
    infrastructure: Centralised   // ignored
    environment: house.HouseEnv(gui, 3, "x") at "localhost"
    executionControl: jason.control.ExecutionControl
    agents:
        santa;
        edna  secretary.asl [beliefs="group_size(3,elf)"];
        elf   worker.asl    [beliefs="kind(elf), secretary(edna)", goals="start"] #10;
        spy   "spy.asl" at "c1";
        bob   [verbose=1, beliefs="receiver(maria)"] at "c2";
    aslSourcePath: "src/asl"; "lib";
    classpath: "lib/x.jar";
    directives: ld=myp.LoggerDirective;
}
"""


def test_parse_every_section(tmp_path: Path) -> None:
    mas = parse_mas2j(write(tmp_path, "full.mas2j", FULL))
    assert mas.name == "full_house"
    assert mas.environment == "house.HouseEnv"
    assert mas.environment_args == ("gui", "3", "x")
    assert mas.source_paths == ("src/asl", "lib")
    assert [a.name for a in mas.agents] == ["santa", "edna", "elf", "spy", "bob"]
    santa, edna, elf, spy, bob = mas.agents
    assert (santa.source, santa.count, santa.options) == (None, 1, ())
    assert edna.source == "secretary.asl" and edna.option("beliefs") == "group_size(3,elf)"
    assert elf.count == 10 and elf.option("goals") == "start"
    assert elf.option("beliefs") == "kind(elf), secretary(edna)"
    assert elf.names() == [f"elf{i}" for i in range(1, 11)]
    assert spy.source == "spy.asl"
    assert bob.option("verbose") == "1" and bob.option("beliefs") == "receiver(maria)"
    assert bob.option("nothing") is None
    assert santa.names() == ["santa"]


def test_count_before_options_and_java_classes(tmp_path: Path) -> None:
    mas = parse_mas2j(
        write(
            tmp_path,
            "j.mas2j",
            """MAS j {
    agents:
        p #3;
        mds mds.asl agentArchClass arch.MyArch agentClass mds.MDSAgent #2;
        q q.asl beliefBaseClass jason.bb.TextPersistentBB("q.bb");
}""",
        ),
    )
    p, mds, q = mas.agents
    assert p.names() == ["p1", "p2", "p3"] and p.source is None
    assert mds.java_classes == (("agentArchClass", "arch.MyArch"), ("agentClass", "mds.MDSAgent"))
    assert mds.count == 2 and mds.source == "mds.asl"
    assert q.java_classes == (("beliefBaseClass", "jason.bb.TextPersistentBB"),)
    assert mas.environment is None


def test_source_paths_and_every_option_form(tmp_path: Path) -> None:
    mas = parse_mas2j(
        write(
            tmp_path,
            "p.mas2j",
            """MAS p {
    infrastructure: Local(x, [1, "two"])
    environment: e.Env(f(1), [a, b], "s")
    agents: a src/ag.asl [goals=go, nrcbp=2]; b ./lib/b; c "c.asl" #2 at "h";
    classpath: "x.jar"; "y.jar";
    directives: d1 = my.D; d2 = my.E(3);
}""",
        )
    )
    assert mas.environment == "e.Env" and mas.environment_args == ("f(1)", "[a, b]", "s")
    a, b, c = mas.agents
    assert (a.source, a.options) == ("src/ag.asl", (("goals", "go"), ("nrcbp", "2")))
    assert b.source == "./lib/b" and (c.source, c.count) == ("c.asl", 2)


@pytest.mark.parametrize(
    "text, words",
    [
        ("agents: a;", ":1:1: a .mas2j file starts with 'MAS name {'"),
        ("MAS {\n agents: a; }", ":1:5: expected the name of the MAS"),
        # Jason's grammar: an unknown section is an error, wherever it is
        ("MAS m {\n  agents: a;\n  bogus: x;\n}", ":3:3: expected an agent or a section"),
        (
            "MAS m {\n  infrastructure: Centralised\n  bogus: x;\n  agents: a;\n}",
            ":3:3: expected a section",
        ),
        ("MAS m {\n  agents: a b c;\n}", ":2:15: unexpected 'c' in the declaration of agent 'a'"),
        (
            "MAS m {\n  agents: a;\n  classpath: x;\n}",
            ":3:14: expected a string (a path) in classpath",
        ),
        ("MAS m {\n  environment: E(1,\n  agents: a;\n}", ":3:9: expected ')', found ':'"),
        ("MAS m {\n  agents: a #;\n}", ":2:14: expected a number after '#'"),
        ("MAS m {\n  infrastructure: Centralised\n}", "declares no agents"),
        ("MAS m {\n  agents: a;\n", ":2:13: expected '}'"),
        ("MAS m {\n  agents: a ~ b;\n}", ":2:13: unexpected character '~'"),
        ("MAS m {\n  agents: a;\n} x", ":3:3: unexpected 'x' after the end of the MAS"),
    ],
)
def test_errors_are_located(tmp_path: Path, text: str, words: str) -> None:
    path = write(tmp_path, "bad.mas2j", text)
    with pytest.raises(Mas2jError) as e:
        parse_mas2j(path)
    message = str(e.value)
    assert message.startswith(str(path)) and words in message, message
    assert "\n" not in message


def test_unreadable_file(tmp_path: Path) -> None:
    with pytest.raises(Mas2jError, match="cannot read"):
        parse_mas2j(tmp_path / "missing.mas2j")


def test_source_file_lookup(tmp_path: Path) -> None:
    write(tmp_path, "src/asl/santa.asl", "")
    write(tmp_path, "lib/secretary.asl", "")
    write(tmp_path, "worker.asl", "")
    mas = parse_mas2j(write(tmp_path, "full.mas2j", FULL))
    by_name = {a.name: a for a in mas.agents}
    assert mas.source_file(by_name["santa"]) == tmp_path / "src/asl" / "santa.asl"
    assert mas.source_file(by_name["edna"]) == tmp_path / "lib" / "secretary.asl"
    assert mas.source_file(by_name["elf"]) == tmp_path / "." / "worker.asl"
    assert not mas.source_file(by_name["bob"]).is_file()
    assert mas.source_file(AgentDecl("x", "noext")).name == "noext.asl"


def test_load_project_from_mas2j(tmp_path: Path) -> None:
    write(
        tmp_path,
        "shop.mas2j",
        """MAS shop {
    agents:
        boss [beliefs="team(2)", goals="open"];
        worker helper.asl [beliefs="shift(night)"] #2;
    aslSourcePath: "src";
}""",
    )
    write(tmp_path, "src/boss.asl", "+!open <- .print(open).\n")
    write(tmp_path, "src/helper.asl", '{ include("common.asl") }\n!hello.\n')
    write(tmp_path, "src/common.asl", "+!hello <- .print(hi).\n")
    project = load_project([str(tmp_path / "shop.mas2j")])
    assert [a.name for a in project.agents] == ["boss", "worker1", "worker2"]
    assert project.description == "MAS shop"
    assert isinstance(project.env, NoEnvironment)
    boss, w1, _ = project.agents
    assert boss.believes("team(2)") and w1.believes("shift(night)")
    assert [print_trigger(e.trigger) for e in boss.events] == [
        "+team(2)[source(self)]",
        "+!open[source(self)]",
    ]
    project = load_project([str(tmp_path / "shop.mas2j")], "accept")
    assert isinstance(project.env, AcceptEnvironment)


def test_load_project_errors(tmp_path: Path) -> None:
    write(tmp_path, "a.asl", "!g.\n")
    write(tmp_path, "java.mas2j", "MAS j {\n environment: Env\n agents: a;\n}\n")
    write(tmp_path, "arch.mas2j", "MAS j {\n agents: a agentArchClass MyArch;\n}\n")
    write(tmp_path, "ghost.mas2j", "MAS j {\n agents: ghost;\n}\n")
    write(tmp_path, "opt.mas2j", 'MAS j {\n agents: a [beliefs="1, 2"];\n}\n')
    (tmp_path / "dir").mkdir()
    cases = [
        ([], "nothing to run"),
        ([str(tmp_path / "java.mas2j")], "the environment Env is a Java class"),
        ([str(tmp_path / "arch.mas2j")], "uses Java classes (agentArchClass MyArch)"),
        ([str(tmp_path / "ghost.mas2j")], "the source of agent ghost was not found"),
        ([str(tmp_path / "opt.mas2j")], "is not a list of literals"),
        ([str(tmp_path / "none.mas2j")], "no such file"),
        ([str(tmp_path / "a.asl"), str(tmp_path / "java.mas2j")], "run on its own"),
        ([str(tmp_path / "dir")], "is a folder"),
        ([str(tmp_path / "b.asl")], "no such file"),
        ([str(tmp_path / "a.asl"), str(tmp_path / "a.asl")], "two agents are called a"),
        ([str(tmp_path / "a.asl")], None),
    ]
    for targets, words in cases:
        if words is None:
            with pytest.raises(ProjectError, match="unknown environment"):
                load_project(targets, "nope")
            continue
        with pytest.raises(ProjectError) as e:
            load_project(targets)
        assert words in str(e.value), (targets, str(e.value))


def test_load_project_names_agents(tmp_path: Path) -> None:
    write(tmp_path, "a.asl", "!g.\n")
    project = load_project(
        [f"x={tmp_path / 'a.asl'}", f"y={tmp_path / 'a.asl'}", str(tmp_path / "a.asl")]
    )
    assert [a.name for a in project.agents] == ["x", "y", "a"]
    write(tmp_path, "bad.asl", "+!g <- .\n")
    with pytest.raises(AgentSpeakSyntaxError):
        load_project([str(tmp_path / "bad.asl")])
