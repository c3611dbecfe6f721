"""``agentbox lint``: load the targets, run the checks of the registry, print and exit.

Targets: an ``.asl`` file (one agent), a ``.mas2j`` project (each agent's file with the
``beliefs``/``goals`` options its lines give, once per distinct options), or a
model folder (its ``agent.asl``, told the model's scenario beliefs, with the percepts of the
model's initial worlds declared). Output: one line per finding, ``file:line:col: CODE message``
and an indented hint, as ruff prints; ``--json`` gives a list of objects.
Exit status: 0 clean (information only), 1 warnings, 2 bad input (a file that cannot be read
or parsed is reported as AB001 and gives 2).
"""

from __future__ import annotations

import json
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TextIO

from agentbox.errors import BadInput
from agentbox.lang.ast import Loc, Program, Struct
from agentbox.lang.errors import AgentSpeakSyntaxError, display_path
from agentbox.lang.parser import parse_file
from agentbox.lint.contexts import CONTEXT_CHECKS
from agentbox.lint.index import Index, Key, Source, key_of
from agentbox.lint.names import NAME_CHECKS
from agentbox.lint.priorities import PRIORITY_CHECKS
from agentbox.lint.registry import CHECKS, Finding, Severity
from agentbox.lint.report import format_report, report_json, write_dot
from agentbox.runtime.mas2j import Mas2jError, option_literals, parse_mas2j
from agentbox.runtime.models import load_model

__all__ = ["ALL_CHECKS", "lint_command", "lint_sources", "load_sources", "selected_codes"]

#: how many worlds per round the percept inference looks at
PERCEPT_WORLDS = 50

#: every check function, by code (the registry's table says what each code means)
ALL_CHECKS: dict[str, Callable[[Index], Iterable[Finding]]] = {
    **NAME_CHECKS,
    **CONTEXT_CHECKS,
    **PRIORITY_CHECKS,
}


def selected_codes(select: str | None, ignore: str | None) -> set[str]:
    """The codes to run: ``--select`` (comma-separated codes or prefixes, e.g. ``AB1,AB201``)
    minus ``--ignore``; an unknown code or prefix is bad input."""

    def expand(spec: str) -> set[str]:
        out: set[str] = set()
        for part in (p.strip().upper() for p in spec.split(",")):
            if not part:
                continue
            match = {c for c in CHECKS if c.startswith(part)}
            if not match:
                raise BadInput(f"no lint code {part} (see docs/lint.md)")
            out |= match
        return out

    codes = expand(select) if select else set(CHECKS)
    if ignore:
        codes -= expand(ignore)
    return codes


def _syntax_finding(e: AgentSpeakSyntaxError) -> Finding:
    """AB001 for a parse error, with a guess at the cause for two defects seen in print: a
    plan with no trigger operator (``pedestrian(_) <- ...``) and a lost trigger line (a
    context ``: ...`` right after a belief)."""
    hint = ""
    line = (e.source_line or "").strip()
    if "expected '^', '-' or '+'" in e.message:
        hint = f"a plan's trigger needs its operator: did you mean +{line.split('<-')[0].strip()}?"
    elif line.startswith(":") or line.startswith("<-"):
        hint = "this plan has no trigger: its trigger line may have been lost"
    return Finding("AB001", e.file, e.line, e.column, e.message, hint)


def _signature(item: object) -> Key | None:
    """A declared percept signature: ``"name/arity"`` or ``(name, arity)``."""
    if isinstance(item, str) and "/" in item:
        name, _, arity = item.rpartition("/")
        neg = name.startswith("~")
        return (name.lstrip("~"), int(arity), neg) if arity.isdigit() else None
    if isinstance(item, tuple) and len(item) == 2 and isinstance(item[1], int):
        return (str(item[0]), item[1], False)
    return None


def _model_percepts(folder: Path) -> tuple[list[Struct], set[Key] | None, bool]:
    """A model's scenario beliefs and the percepts it gives, by the model contract: all of them
    when the model declares ``percept_signatures`` (``"name/arity"`` strings), else those of
    each scenario's initial world and of the worlds its ``advance`` and disturbances reach in
    two rounds — a lower bound, so not complete. (``[]``, None, False) when the model cannot
    be loaded here."""
    try:
        model = load_model(folder)
        world_model = getattr(model, "world", None)
        beliefs: list[Struct] = []
        percepts: set[Key] = set()
        for name in model.scenario_names():
            scenario = model.scenario(name)
            if world_model is None:
                beliefs.extend(model.module.beliefs(scenario))
                continue
            beliefs.extend(world_model.beliefs(scenario))
            frontier = [world_model.initial(scenario)]
            for _ in range(2):
                nxt = []
                for w in frontier[:PERCEPT_WORLDS]:
                    for p in world_model.percepts(scenario, w, model.name):
                        percepts.add(key_of(p))
                    nxt.append(world_model.advance(scenario, w))
                    nxt.extend(d for _, d in world_model.disturbances(scenario, w))
                frontier = nxt
        if world_model is None:
            return beliefs, None, False
        declared = getattr(world_model, "percept_signatures", None)
        if declared:
            sigs = {_signature(d) for d in declared}
            percepts |= {s for s in sigs if s is not None}
        return beliefs, percepts, bool(declared)
    except Exception:  # a model that cannot be loaded here: lint its agent without it
        return [], None, False


def load_sources(
    target: str, include_path: list[str] | None = None
) -> tuple[list[Source], list[Finding]]:
    """The agents a target names, and AB001 findings for files that do not parse."""
    path = Path(target)
    files: list[_Agent] = []
    percepts: set[Key] | None = None
    complete = False
    search = list(include_path or [])
    if path.is_dir():
        agent = path / "agent.asl"
        if not (path / "model.py").is_file() or not agent.is_file():
            raise BadInput(f"{target}: a folder must be a model (model.py and agent.asl)")
        beliefs, percepts, complete = _model_percepts(path)
        files.append(_Agent(path.resolve().name, agent, tuple(beliefs)))
    elif path.suffix == ".mas2j":
        files, folders = _project_agents(path)
        search += [str(folder) for folder in folders]
    elif path.is_file():
        files.append(_Agent(path.stem, path))
    else:
        raise BadInput(f"{target}: no such file")
    sources: list[Source] = []
    errors: list[Finding] = []
    parsed: dict[Path, Program] = {}
    for a in files:
        if not a.file.is_file():
            errors.append(Finding("AB001", str(a.file), 0, 0, "the agent's source file is missing"))
            continue
        program = parsed.get(a.file)
        if program is None:
            try:
                program = parsed[a.file] = parse_file(a.file, search)
            except AgentSpeakSyntaxError as e:
                errors.append(_syntax_finding(e))
                continue
        sources.append(
            Source(
                a.name,
                program,
                str(a.file),
                list(a.beliefs),
                percepts,
                complete,
                extra_goals=list(a.goals),
            )
        )
    _share_tells(sources)
    return sources, errors


@dataclass(frozen=True)
class _Agent:
    """An agent a target names: its name, file, and the beliefs and initial goals given to it
    from outside (a model's scenarios, a ``.mas2j`` line's options)."""

    name: str
    file: Path
    beliefs: tuple[Struct, ...] = ()
    goals: tuple[tuple[Struct, Loc], ...] = ()


def _project_agents(path: Path) -> tuple[list[_Agent], list[Path]]:
    """The agents of a ``.mas2j`` project, each file once per distinct ``beliefs``/``goals``
    options (``worker.asl [beliefs="kind(elf)"] #10`` and ``worker.asl [beliefs=
    "kind(reindeer)"]`` are two agents to lint, the ten elves one), and the project's
    ``aslSourcePath`` folders, searched for includes as ``run`` searches them."""
    if not path.is_file():
        raise BadInput(f"{path}: no such file")
    try:
        mas = parse_mas2j(path)
    except Mas2jError as e:
        raise BadInput(str(e)) from None
    out: list[_Agent] = []
    seen: set[tuple[Path, str | None, str | None]] = set()
    for decl in mas.agents:
        src = mas.source_file(decl)
        key = (src, decl.option("beliefs"), decl.option("goals"))
        if key in seen:
            continue
        seen.add(key)
        try:
            beliefs = option_literals(decl.option("beliefs"), path, decl.name, "beliefs")
            goals = option_literals(decl.option("goals"), path, decl.name, "goals")
        except Mas2jError as e:
            raise BadInput(str(e)) from None
        where = Loc(str(path), 0, 0)
        out.append(_Agent(decl.name, src, tuple(beliefs), tuple((g, where) for g in goals)))
    return out, mas.source_folders()


_TELL = {"tell", "signal"}


def _share_tells(sources: list[Source]) -> None:
    """Beliefs one agent ``.send``s with ``tell`` may arrive at any other (the receiver is often
    a variable), so each agent counts them as believable; goals sent with ``achieve`` may be
    adopted with any arguments."""
    told: set[Key] = set()
    achieved: set[Key] = set()
    for s in sources:
        for call, _ in Index(s).calls:
            if call.functor in (".send", ".broadcast") and len(call.args) >= 2:
                perf, content = call.args[-2], call.args[-1]
                if isinstance(perf, Struct) and isinstance(content, Struct):
                    if perf.functor in _TELL:
                        told.add(key_of(content))
                    elif perf.functor == "achieve":
                        achieved.add(key_of(content))
    for s in sources:
        s.told |= told
        s.achieved |= achieved


def lint_sources(sources: list[Source], codes: set[str]) -> list[Finding]:
    """Every finding of the selected checks over the agents, sorted by place, without repeats
    (an included file linted through two agents reports once)."""
    out: set[Finding] = set()
    for s in sources:
        ix = Index(s)
        done: set[Callable[[Index], Iterable[Finding]]] = set()
        for code, fn in ALL_CHECKS.items():
            if code in codes and fn not in done:
                done.add(fn)  # one function may report several codes
                out.update(_normal(f) for f in fn(ix) if f.code in codes)
    return sorted(out, key=lambda f: (display_path(f.file), f.line, f.column, f.code, f.message))


def _normal(f: Finding) -> Finding:
    return replace(f, file=display_path(f.file))


def format_finding(f: Finding) -> str:
    """``file:line:col: CODE message`` and, indented below, the hint."""
    where = display_path(f.file) + (f":{f.line}:{f.column}" if f.line > 0 else "")
    sev = "" if f.severity is Severity.WARNING else f"[{f.severity.value}] "
    text = f"{where}: {f.code} {sev}{f.message}"
    if f.hint:
        text += f"\n    hint: {f.hint}"
    return text


def as_json(f: Finding) -> dict[str, object]:
    return {
        "code": f.code,
        "name": f.check.name,
        "severity": f.severity.value,
        "file": display_path(f.file),
        "line": f.line,
        "column": f.column,
        "message": f.message,
        "hint": f.hint,
        **({"extra": f.extra} if f.extra else {}),
    }


def _summary(findings: list[Finding]) -> Iterator[str]:
    counts: dict[str, int] = {}
    for f in findings:
        counts[f.severity.value] = counts.get(f.severity.value, 0) + 1
    if not findings:
        yield "agentbox lint: no problems found"
    else:
        parts = ", ".join(
            f"{n} {k}{'s' if n > 1 and k != 'info' else ''}" for k, n in counts.items()
        )
        yield f"agentbox lint: {parts}"


def lint_command(
    targets: list[str],
    *,
    select: str | None = None,
    ignore: str | None = None,
    json_output: bool = False,
    report: bool = False,
    dot_file: str | None = None,
    include_path: list[str] | None = None,
    out: TextIO,
) -> int:
    """Lint the targets, print, and return the exit status (0 clean, 1 warnings, 2 bad input)."""
    codes = selected_codes(select, ignore)
    sources: list[Source] = []
    findings: list[Finding] = []
    for t in targets:
        s, errors = load_sources(t, include_path)
        sources.extend(s)
        findings.extend(errors)
    findings.extend(lint_sources(sources, codes))
    if json_output:
        doc: dict[str, object] = {"findings": [as_json(f) for f in findings]}
        if report:
            doc["report"] = report_json(sources)
        out.write(json.dumps(doc, indent=2) + "\n")
    else:
        for f in findings:
            out.write(format_finding(f) + "\n")
        if report:
            out.write(format_report(sources))
        for line in _summary(findings):
            out.write(line + "\n")
    if dot_file:
        write_dot(sources, dot_file)
    if any(f.code == "AB001" for f in findings):
        return 2
    if any(f.severity is not Severity.INFO for f in findings):
        return 1
    return 0
