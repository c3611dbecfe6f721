"""``agentbox check`` and ``agentbox replay``: the CLI's logic, testable in Python."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any, TextIO

from agentbox.errors import BadInput
from agentbox.runtime.commands import chosen_selection
from agentbox.runtime.models import Model, ModelError, load_model
from agentbox.runtime.trace import write_trace
from agentbox.verify.checking import Verification, check_property
from agentbox.verify.explain import explain, format_steps
from agentbox.verify.html import write_viewer
from agentbox.verify.properties import Property, PropertyFileError, expand, load_properties
from checker import Fairness, LTLSyntaxError, ProgressInfo, UnknownAtom, Verdict, parse
from checker.ltl.syntax import atoms as formula_atoms
from checker.props import PropertyError

__all__ = ["EXIT_HOLDS", "EXIT_INCOMPLETE", "EXIT_VIOLATED", "check_command", "find_properties"]

EXIT_HOLDS, EXIT_VIOLATED, EXIT_INCOMPLETE = 0, 1, 3


def find_properties(model: Model) -> Path | None:
    """The model's ``.props`` file: ``properties/NAME.props`` beside the models folder, or in
    the working directory's ``properties/``."""
    name = f"{model.name}.props"
    for base in (model.folder.resolve().parent.parent, Path.cwd()):
        candidate = base / "properties" / name
        if candidate.is_file():
            return candidate
    return None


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
            f"{model.folder}: no properties/{model.name}.props found; give --props FILE or --ltl FORMULA"
        )
    library = load_properties(path)
    if every or not names:
        if not every and not names:
            raise BadInput(
                "choose what to check: --property NAME (repeatable), --all or --ltl FORMULA"
            )
        chosen = library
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
    as_json: bool = False,
    trace_file: str | None = None,
    html_file: str | None = None,
    world: bool = True,
    progress: bool = True,
    out: TextIO | None = None,
    err: TextIO | None = None,
) -> int:
    """Check properties and report; the exit status (0 all hold, 1 some violated, 3 some
    incomplete and none violated). Bad input raises :class:`BadInput`."""
    out = out or sys.stdout
    err = err or sys.stderr
    for f in (trace_file, html_file):
        if f is not None and not Path(f).resolve().parent.is_dir():
            raise BadInput(f"{f}: the folder does not exist")
    try:
        model = load_model(target)
        chosen_scenario = model.scenario(scenario)
    except ModelError as e:
        raise BadInput(str(e)) from None
    props = _chosen(
        model, props_file, properties or [], every, ltl, fair_weak or [], fair_strong or []
    )
    scenario_name = str(getattr(chosen_scenario, "name", scenario))
    sel = chosen_selection(selection)
    runs: list[Verification] = []
    for prop in props:
        try:
            runs.append(
                check_property(
                    model,
                    chosen_scenario,
                    prop,
                    selection=sel,
                    intentions_any=intentions == "any",
                    max_states=max_states,
                    time_limit=time_limit,
                    progress=_progress(prop.name, err) if progress else False,
                )
            )
        except UnknownAtom as e:
            raise BadInput(f"{prop.location}: {prop.name}: {e}") from None
        except (LTLSyntaxError, PropertyError) as e:
            raise BadInput(f"{prop.location}: {prop.name}: {e}") from None
    documents = {
        v.property.name: _document(v, target, scenario_name, scenario)
        for v in runs
        if v.result.trace is not None
    }
    if as_json:
        out.write(json.dumps(_json(runs, documents, target, scenario_name), indent=1) + "\n")
    else:
        _report(runs, documents, target, scenario_name, world, out)
    _write_files(runs, documents, trace_file, html_file, err)
    verdicts = {v.result.verdict for v in runs}
    if Verdict.VIOLATED in verdicts:
        return EXIT_VIOLATED
    if Verdict.INCOMPLETE in verdicts:
        return EXIT_INCOMPLETE
    return EXIT_HOLDS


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


def _report(
    runs: list[Verification],
    documents: dict[str, dict[str, Any]],
    target: str,
    scenario: str,
    world: bool,
    out: TextIO,
) -> None:
    from rich import box
    from rich.console import Console
    from rich.table import Table

    console = Console(file=out, width=110, highlight=False, force_terminal=False, color_system=None)
    intentions = (
        "every schedule" if runs and runs[0].system.intentions_any else "the selection's schedule"
    )
    selection = runs[0].system.base_selection.name if runs else ""
    console.print(
        f"{target}, scenario {scenario}: {len(runs)} propert{'y' if len(runs) == 1 else 'ies'} "
        f"({selection} selection, {intentions})"
    )
    table = Table(box=box.SIMPLE_HEAD, show_edge=False, pad_edge=False)
    for col, justify in (
        ("property", "left"),
        ("verdict", "left"),
        ("states", "right"),
        ("transitions", "right"),
        ("time", "right"),
    ):
        table.add_column(col, justify=justify)  # type: ignore[arg-type]
    for v in runs:
        r = v.result
        verdict = str(r.verdict)
        if r.reason:
            verdict += f" ({r.reason})"
        table.add_row(
            v.property.name, verdict, f"{r.states:,}", f"{r.transitions:,}", f"{r.seconds:.2f} s"
        )
    console.print(table)
    for v in runs:
        doc = documents.get(v.property.name)
        if doc is None:
            continue
        r = v.result
        kind = "a lasso: a path, then a loop forever" if doc["loop_start"] is not None else "a path"
        out.write(f"\n{v.property.name} is violated ({r.violation}): {v.property.says}\n")
        out.write(f"  {v.property.formula}\n")
        out.write(f"Counterexample, {kind}, {len(doc['steps'])} states:\n")
        out.write(format_steps(doc, world=world) + "\n")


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
    """A trace written by ``run --trace`` or ``check --trace``."""
    try:
        doc = json.loads(Path(path).read_text(encoding="utf-8"))
    except OSError as e:
        raise BadInput(f"{path}: cannot read it ({e.strerror})") from None
    except json.JSONDecodeError as e:
        raise BadInput(f"{path}:{e.lineno}:{e.colno}: not JSON: {e.msg}") from None
    if not isinstance(doc, dict) or doc.get("format") != "agentbox-trace":
        raise BadInput(f"{path}: not an agentbox trace")
    return doc


__all__ += ["PropertyFileError", "read_trace"]
