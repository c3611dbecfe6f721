"""``agentbox check`` and ``agentbox replay``: the CLI's logic, testable in Python."""

from __future__ import annotations

import functools
import json
import sys
from pathlib import Path
from typing import Any, TextIO

from agentbox.errors import BadInput
from agentbox.lang.files import read_text
from agentbox.runtime.commands import check_trace_file, chosen_selection
from agentbox.runtime.models import Model, ModelError, load_model
from agentbox.runtime.trace import write_trace
from agentbox.verify.checking import (
    Verification,
    check_names,
    check_property,
    prepare,
)
from agentbox.verify.explain import explain, format_steps
from agentbox.verify.html import write_viewer
from agentbox.verify.properties import Property, PropertyFileError, expand, load_properties
from agentbox.verify.vacuity import AtomWatch
from checker import Fairness, LTLSyntaxError, ProgressInfo, UnknownAtom, Verdict, parse
from checker.checkpoint import CheckpointError, fix_hash_seed, seed_in
from checker.cluster import ClusterError
from checker.ltl.syntax import atoms as formula_atoms
from checker.monitor import default_memory_limit_mb, parse_size
from checker.parallel import Distribution
from checker.props import PropertyError

__all__ = [
    "EXIT_HOLDS",
    "EXIT_INCOMPLETE",
    "EXIT_INTERRUPTED",
    "EXIT_VIOLATED",
    "check_command",
    "find_properties",
]

EXIT_HOLDS, EXIT_VIOLATED, EXIT_INCOMPLETE, EXIT_INTERRUPTED = 0, 1, 3, 130


def find_properties(model: Model) -> Path | None:
    """The model's ``.props`` file: ``NAME.props`` in the model folder, or the folder's only
    ``.props`` file (a folder copied under another name); None when there is none."""
    if model.props_file.is_file():
        return model.props_file
    found = sorted(model.folder.glob("*.props"))
    return found[0] if len(found) == 1 else None


def _chosen(
    model: Model,
    props_file: str | None,
    names: list[str],
    every: bool,
    ltl: str | None,
    fair_weak: list[str],
    fair_strong: list[str],
) -> list[Property]:
    fairness = tuple(Fairness("weak", p) for p in fair_weak) + tuple(
        Fairness("strong", p) for p in fair_strong
    )
    if ltl is not None:
        if names or every:
            raise BadInput("give --ltl, or --property/--all, not both")
        try:
            expanded = expand(ltl)
            parse(expanded)
        except ValueError as e:
            raise BadInput(f"--ltl: {e}") from None
        except LTLSyntaxError as e:
            raise BadInput(f"--ltl: {e}") from None
        return [Property("ltl", "the formula given with --ltl", ltl, fairness, "--ltl", expanded)]
    path = Path(props_file) if props_file else find_properties(model)
    if path is None:
        raise BadInput(
            f"{model.folder}: no {model.name}.props in the folder; give --props FILE or --ltl FORMULA"
        )
    library = load_properties(path)
    if every or not names:
        if not every and not names:
            raise BadInput(
                "choose what to check: --property NAME (repeatable), --all or --ltl FORMULA"
            )
        chosen = library
        if not chosen:
            raise BadInput(f"{path}: the file defines no property")
    else:
        known = {p.name: p for p in library}
        chosen = []
        for n in names:
            if n not in known:
                raise BadInput(f"{path}: no property {n} (the properties are: {', '.join(known)})")
            chosen.append(known[n])
    if fairness:
        chosen = [
            Property(p.name, p.says, p.formula, p.fairness + fairness, p.location, p.ltl)
            for p in chosen
        ]
    return chosen


def check_command(
    target: str,
    *,
    scenario: str | None = None,
    properties: list[str] | None = None,
    every: bool = False,
    ltl: str | None = None,
    props_file: str | None = None,
    fair_weak: list[str] | None = None,
    fair_strong: list[str] | None = None,
    selection: str | None = None,
    intentions: str = "selection",
    max_states: int | None = None,
    time_limit: float | None = None,
    memory_limit: str | float | None = None,
    as_json: bool = False,
    trace_file: str | None = None,
    html_file: str | None = None,
    world: bool = True,
    progress: bool = True,
    workers: int = 1,
    cluster: str | None = None,
    checkpoint: str | None = None,
    checkpoint_every: float = 60.0,
    resume: str | None = None,
    fingerprints: bool = False,
    agent_file: str | None = None,
    include_path: list[str] | None = None,
    reduction: bool = False,
    random_walks: int | None = None,
    walk_depth: int = 100,
    seed: int = 0,
    out: TextIO | None = None,
    err: TextIO | None = None,
) -> int:
    """Check properties and report; the exit status (0 all hold, 1 some violated, 3 some
    incomplete and none violated, 130 interrupted). Bad input raises :class:`BadInput`.

    ``memory_limit`` is a size (``8G``, ``500M``) or a number of MB; by default a share of the
    memory available at start (`checker.monitor.default_memory_limit_mb`). Each property's
    row is printed as soon as it is checked; Ctrl-C keeps the rows printed so far and reports
    them (and their counterexamples) before exiting with 130."""
    out = out or sys.stdout
    err = err or sys.stderr
    memory_mb = _memory_limit(memory_limit)
    for option, f in (("--trace", trace_file), ("--html", html_file)):
        if f is not None:
            check_trace_file(f, option)  # before the search, not after it
    try:
        model = load_model(target, agent_file, include_path or ())
        chosen_scenario = model.scenario(scenario)
    except ModelError as e:
        raise BadInput(str(e)) from None
    props = _chosen(
        model, props_file, properties or [], every, ltl, fair_weak or [], fair_strong or []
    )
    scenario_name = str(getattr(chosen_scenario, "name", scenario))
    sel = chosen_selection(selection)
    runs: list[Verification] = []
    table = None if as_json else _Table(props, target, scenario_name, out)

    warned: set[str] = set()

    def warn(message: str) -> None:  # once per kind of growth, not once per property
        kind = message.split(" (")[0]
        if kind not in warned:
            warned.add(kind)
            err.write(message + "\n")
            err.flush()

    names = check_names(model, chosen_scenario, props, selection=sel)
    if names.unknown is not None:  # before any search: a misspelt name makes it vacuous
        raise BadInput(f"{_where(names.unknown[0])}: {names.unknown[1]}")
    for message in names.warnings:
        err.write(message + "\n")
    err.flush()
    interrupted = False
    try:
        for prop in props:
            try:
                v = check_property(
                    model,
                    chosen_scenario,
                    prop,
                    selection=sel,
                    intentions_any=intentions == "any",
                    max_states=max_states,
                    time_limit=time_limit,
                    memory_limit_mb=memory_mb,
                    progress=_progress(prop.name, err) if progress else False,
                    warn=warn,
                    distribution=_distribution(
                        target,
                        scenario,
                        prop,
                        selection,
                        intentions == "any",
                        workers,
                        cluster,
                        checkpoint,
                        checkpoint_every,
                        resume,
                        reduction,
                    ),
                    store="fingerprint" if fingerprints else "full",
                    reduction=reduction,
                    random_walks=random_walks,
                    walk_depth=walk_depth,
                    seed=seed,
                )
            except (UnknownAtom, LTLSyntaxError, PropertyError) as e:
                raise BadInput(f"{_where(prop)}: {e}") from None
            except (CheckpointError, ClusterError) as e:
                raise BadInput(str(e)) from None
            runs.append(v)
            if table is not None:
                table.row(v)
    except KeyboardInterrupt:
        interrupted = True
    documents = {
        v.property.name: {**_document(v, target, scenario_name, scenario), **model.origin()}
        for v in runs
        if v.result.trace is not None
    }
    if as_json:
        doc = _json(runs, documents, target, scenario_name)
        doc["interrupted"] = interrupted
        out.write(json.dumps(doc, indent=1) + "\n")
    elif table is not None:
        table.summary(runs, interrupted)
        _counterexamples(runs, documents, world, out)
    _write_files(runs, documents, trace_file, html_file, err)
    verdicts = {v.result.verdict for v in runs}
    if interrupted:
        return EXIT_INTERRUPTED
    if Verdict.VIOLATED in verdicts:
        return EXIT_VIOLATED
    if Verdict.INCOMPLETE in verdicts:
        return EXIT_INCOMPLETE
    return EXIT_HOLDS


def _distribution(
    target: str,
    scenario: str | None,
    prop: Property,
    selection: str | None,
    intentions_any: bool,
    workers: int,
    cluster: str | None,
    checkpoint: str | None,
    every: float,
    resume: str | None,
    reduction: bool,
) -> Distribution | None:
    """How to spread the search of `prop` (None: one process, as usual); checkpoints of each
    property go to a folder of its own."""
    if workers == 1 and cluster is None and checkpoint is None and resume is None:
        return None
    factory = None
    if cluster is not None:
        factory = functools.partial(
            worker_system, target, scenario, prop, selection, intentions_any, reduction
        )
    return Distribution(
        workers=workers if cluster is None or workers > 1 else 0,
        cluster=cluster,
        factory=factory,
        checkpoint=str(Path(checkpoint) / prop.name) if checkpoint is not None else None,
        resume=str(Path(resume) / prop.name) if resume is not None else None,
        checkpoint_every=every,
        key=f"{target} {scenario or ''} {prop.name}: {prop.expanded()}",
    )


def worker_system(
    target: str,
    scenario: str | None,
    prop: Property,
    selection: str | None,
    intentions_any: bool,
    reduction: bool = False,
) -> AtomWatch:
    """The system of `check_property` rebuilt from the model's folder (in a cluster worker)."""
    model = load_model(target)
    return prepare(
        model,
        model.scenario(scenario),
        prop,
        selection=chosen_selection(selection),
        intentions_any=intentions_any,
        reduction=reduction,
    ).seen


def with_hash_seed(resume: str | None) -> None:
    """Re-run this command under a fixed hash seed unless it has one: checkpoints store
    fingerprints, which are hashes (a resumed check takes the seed of its checkpoint)."""
    wanted = None
    if resume is not None:
        for meta in sorted(Path(resume).glob("*/meta.json")):
            wanted = seed_in(meta.parent)
            break
    fix_hash_seed(wanted)


def _memory_limit(limit: str | float | None) -> float | None:
    """The memory limit in MB: a size as written, a number of MB, or the default."""
    if limit is None:
        return default_memory_limit_mb()
    if isinstance(limit, str):
        try:
            return parse_size(limit)
        except ValueError as e:
            raise BadInput(f"--memory-limit: {e}") from None
    if limit <= 0:
        raise BadInput("--memory-limit: the memory size must be more than 0")
    return float(limit)


def _progress(name: str, err: TextIO) -> Any:
    """Progress lines on stderr (every couple of seconds of a long check), naming the property."""

    def show(info: ProgressInfo) -> None:
        err.write(f"{name}: {info.line()}\n")
        err.flush()

    return show


def _document(v: Verification, target: str, scenario: str, source: str | None) -> dict[str, Any]:
    r = v.result
    assert r.trace is not None
    doc = explain(
        v.system,
        r.trace,
        target=target,
        scenario=scenario,
        property_name=v.property.name,
        formula=v.property.formula,
        result={"verdict": str(r.verdict), "violation": r.violation, "states": r.states},
    )
    doc["selection"] = v.system.base_selection.name
    doc["scenario_source"] = source or scenario
    doc["says"] = v.property.says
    doc["ltl"] = v.property.expanded()
    doc["property_atoms"] = sorted(formula_atoms(parse(doc["ltl"])))
    return doc


class _Table:
    """The table of verdicts, printed a row at a time as each property is checked (and
    flushed), its header with the first row; a property's reason for being incomplete goes
    at the end of its row, so that the columns stay aligned."""

    def __init__(self, props: list[Property], target: str, scenario: str, out: TextIO) -> None:
        self.count = len(props)
        self.target = target
        self.scenario = scenario
        self.out = out
        self.width = max([len("property"), *(len(p.name) for p in props)])
        self.started = False

    def _line(self, name: str, verdict: str, states: str, transitions: str, time: str) -> str:
        return f"{name:<{self.width}}   {verdict:<10}   {states:>9}   {transitions:>11}   {time:>9}"

    def row(self, v: Verification) -> None:
        out = self.out
        if not self.started:
            self.started = True
            intentions = "every schedule" if v.system.intentions_any else "the selection's schedule"
            n = self.count
            out.write(
                f"{self.target}, scenario {self.scenario}: {n} propert{'y' if n == 1 else 'ies'} "
                f"({v.system.base_selection.name} selection, {intentions})\n"
            )
            head = self._line("property", "verdict", "states", "transitions", "time")
            out.write(head + "\n" + "─" * len(head) + "\n")
        r = v.result
        line = self._line(
            v.property.name,
            verdict_text(v),
            f"{r.states:,}",
            f"{r.transitions:,}",
            f"{r.seconds:.2f} s",
        )
        if r.reason:
            line += f"   ({r.reason})"
        if v.vacuous:
            line += "   (holds vacuously: see below)"
        out.write(line + "\n")
        out.flush()

    def summary(self, runs: list[Verification], interrupted: bool) -> None:
        counts: dict[str, int] = {}
        for v in runs:
            key = {"holds": "hold"}.get(verdict_text(v), verdict_text(v))
            counts[key] = counts.get(key, 0) + 1
        tally = ", ".join(f"{n} {what}" for what, n in counts.items()) or "none checked"
        if interrupted:
            line = f"interrupted after {len(runs)} of {self.count} properties: {tally}"
        else:
            line = f"{len(runs)} propert{'y' if len(runs) == 1 else 'ies'}: {tally}"
        self.out.write(line + "\n")
        self.out.flush()


def _counterexamples(
    runs: list[Verification], documents: dict[str, dict[str, Any]], world: bool, out: TextIO
) -> None:
    for v in runs:
        if v.vacuous:
            out.write(
                f"\nwarning: {v.property.name} holds vacuously: {v.vacuous}\n"
                f"  {v.property.formula}\n"
            )
        doc = documents.get(v.property.name)
        if doc is None:
            continue
        r = v.result
        kind = "a lasso: a path, then a loop forever" if doc["loop_start"] is not None else "a path"
        out.write(f"\n{v.property.name} is violated ({r.violation}): {v.property.says}\n")
        out.write(f"  {v.property.formula}\n")
        out.write(f"Counterexample, {kind}, {len(doc['steps'])} states:\n")
        out.write(format_steps(doc, world=world) + "\n")


def _where(prop: Property) -> str:
    """Where a property comes from, for messages: ``file:line: name``, or ``--ltl``."""
    return "--ltl" if prop.location == "--ltl" else f"{prop.location}: {prop.name}"


def verdict_text(v: Verification) -> str:
    """The verdict as the table and the JSON give it: ``vacuous`` for a property that holds
    vacuously (exit status 0, as holds), otherwise the checker's."""
    return "vacuous" if v.vacuous else str(v.result.verdict)


def _json(
    runs: list[Verification], documents: dict[str, dict[str, Any]], target: str, scenario: str
) -> dict[str, Any]:
    return {
        "target": target,
        "scenario": scenario,
        "results": [
            {
                "property": v.property.name,
                "says": v.property.says,
                "formula": v.property.formula,
                "ltl": v.property.expanded(),
                "fairness": [str(f) for f in v.fairness],
                **{
                    k: val
                    for k, val in v.result.to_json().items()
                    if k not in ("trace", "property")
                },
                "verdict": verdict_text(v),
                "vacuity": v.vacuous,
                "counterexample": documents.get(v.property.name),
            }
            for v in runs
        ],
    }


def _write_files(
    runs: list[Verification],
    documents: dict[str, dict[str, Any]],
    trace_file: str | None,
    html_file: str | None,
    err: TextIO,
) -> None:
    if not documents:
        for f in (trace_file, html_file):
            if f is not None:
                err.write(
                    f"agentbox: every property holds or is incomplete: no counterexample to write to {f}\n"
                )
        return
    several = len(documents) > 1
    for name, doc in documents.items():
        if trace_file is not None:
            path = _per_property(trace_file, name) if several else Path(trace_file)
            write_trace(path, doc)
            err.write(f"agentbox: wrote the counterexample of {name} to {path}\n")
        if html_file is not None:
            path = _per_property(html_file, name) if several else Path(html_file)
            write_viewer(path, doc)
            err.write(f"agentbox: wrote the viewer of {name}'s counterexample to {path}\n")


def _per_property(file: str, name: str) -> Path:
    p = Path(file)
    return p.with_name(f"{p.stem}.{name}{p.suffix}")


def read_trace(path: str) -> dict[str, Any]:
    """A trace written by ``run --trace`` or ``check --trace`` (read with the size bound of
    every input file, so that ``/dev/zero`` is refused rather than read until memory runs out)."""
    try:
        doc = json.loads(read_text(path))
    except FileNotFoundError:
        raise BadInput(f"{path}: no such file") from None
    except OSError as e:
        raise BadInput(f"{path}: cannot read it ({e.strerror})") from None
    except UnicodeDecodeError as e:
        raise BadInput(f"{path}: not a text file (byte {e.start} is not UTF-8)") from None
    except json.JSONDecodeError as e:
        raise BadInput(f"{path}:{e.lineno}:{e.colno}: not JSON: {e.msg}") from None
    except RecursionError:
        raise BadInput(f"{path}: not an agentbox trace (JSON nested too deeply)") from None
    if not isinstance(doc, dict) or doc.get("format") != "agentbox-trace":
        raise BadInput(f"{path}: not an agentbox trace")
    return doc


__all__ += ["PropertyFileError", "read_trace"]
