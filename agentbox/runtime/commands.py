"""``agentbox run``: load the target, run it, report — the CLI's logic, testable in Python."""

from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import TextIO

from agentbox.errors import BadInput
from agentbox.runtime.models import run_model
from agentbox.runtime.platform import attach_platform
from agentbox.runtime.profile import Profile
from agentbox.runtime.project import ProjectError, load_project
from agentbox.runtime.runner import Runner, RunOptions
from agentbox.runtime.trace import trace_document, write_trace
from agentbox.semantics.selection import Selection, selection_named

__all__ = ["check_trace_file", "chosen_selection", "run_command"]


def chosen_selection(name: str | None) -> Selection | None:
    """The selection named on the command line (None: the agent's default); bad input for a
    name no selection is registered under."""
    try:
        return selection_named(name)
    except ValueError as e:
        raise BadInput(str(e)) from None


def check_trace_file(trace_file: str, option: str = "--trace") -> None:
    """Bad input unless an output file (``--trace``, ``--profile``) can be written to
    ``trace_file``: checked before the run, so that a long run is not lost to a mistyped or
    read-only folder. Nothing is left behind."""
    path = Path(trace_file)
    folder = path.parent
    if path.is_dir():
        raise BadInput(f"{option} {trace_file}: is a folder, not a file")
    if not folder.is_dir():
        raise BadInput(f"{option} {trace_file}: the folder {folder} does not exist")
    existed = path.exists()
    if existed and not os.access(path, os.W_OK):
        raise BadInput(f"{option} {trace_file}: the file cannot be written")
    if not existed and not os.access(folder, os.W_OK | os.X_OK):
        raise BadInput(f"{option} {trace_file}: cannot write in the folder {folder}")
    # tried as well: permissions say yes to root, yet /proc or a read-only mount refuse
    try:
        with open(path, "a", encoding="utf-8"):
            pass
    except OSError as e:
        raise BadInput(f"{option} {trace_file}: cannot write it ({e.strerror})") from None
    if not existed:
        path.unlink()


def run_command(
    targets: list[str],
    *,
    env_spec: str | None = None,
    scenario: str | None = None,
    max_cycles: int | None = None,
    seed: int | None = None,
    selection: str | None = None,
    realtime: bool = False,
    log_actions: bool = False,
    verbose: bool = False,
    trace_file: str | None = None,
    asynchronous: bool = False,
    world: bool = True,
    include_path: list[str] | None = None,
    agent_file: str | None = None,
    stats: bool = False,
    quiet: bool = False,
    profile_file: str | None = None,
    out: TextIO | None = None,
    err: TextIO | None = None,
) -> int:
    """Run and return the exit status (0 normal end, 1 an unhandled error in an agent or the
    environment). Bad input raises an exception the CLI reports with status 2. ``quiet``: a
    model folder's run shows only the agent's own output (see ``run_model``).
    ``profile_file``: write the reasoning profile's plot there (an SVG) and its table to
    ``err`` (agentbox.runtime.profile)."""
    out = out or sys.stdout
    err = err or sys.stderr
    sel = chosen_selection(selection)
    if trace_file:
        check_trace_file(trace_file)
    if profile_file:
        check_trace_file(profile_file, "--profile")
    profile = Profile(" ".join(targets)) if profile_file else None
    if len(targets) == 1 and (Path(targets[0]) / "model.py").is_file():
        code = run_model(
            Path(targets[0]),
            scenario=scenario,
            selection=sel,
            max_cycles=max_cycles,
            seed=seed,
            log_actions=log_actions,
            verbose=verbose,
            trace_file=trace_file,
            asynchronous=asynchronous,
            world=world,
            quiet=quiet,
            profile=profile,
            agent_file=agent_file,
            include_path=include_path or (),
            out=out,
            err=err,
        )
        if profile is not None and profile_file:
            write_profile(profile, profile_file, err)
        return code
    if scenario is not None:
        raise BadInput("--scenario is for model folders")
    if agent_file is not None:
        raise BadInput("--agent is for model folders (otherwise name the agent files as targets)")
    try:
        project = load_project(targets, env_spec, sel, include_path)
    except ProjectError as e:
        raise BadInput(str(e)) from None
    trace: list[dict[str, object]] | None = [] if trace_file else None
    options = RunOptions(
        max_cycles=max_cycles,
        seed=seed,
        realtime=realtime,
        log_actions=log_actions,
        verbose=verbose,
        asynchronous=asynchronous,
        trace=trace,
        profile=profile,
    )
    runner = Runner(project.agents, project.env, options, out, err)
    attach_platform(runner, project.source_paths, sel)
    if verbose:
        for a in project.agents:
            err.write(f"[{a.name}] selection: {a.selection.name}\n")
            for w in a.config.warnings:
                err.write(f"[{a.name}] warning: {w}\n")
    result = runner.run()
    for m in result.messages:
        err.write(f"agentbox: {m}\n")
    if verbose or stats:
        cycles = sum(a.cycles for a in project.agents)
        err.write(
            f"agentbox: run ended ({result.reason}) after {result.rounds} rounds, "
            f"{cycles} reasoning cycles\n"
        )
    if trace is not None and trace_file:
        write_trace(
            trace_file,
            trace_document("run", project.description, [a.name for a in project.agents], trace),
        )
    if profile is not None and profile_file:
        write_profile(profile, profile_file, err)
    return 1 if result.failed else 0


def write_profile(profile: Profile, path: str, err: TextIO) -> None:
    """The profile's table on ``err`` and its plot in ``path`` (an SVG)."""
    err.write("reasoning profile (per cycle):\n" + profile.table())
    try:
        Path(path).write_text(profile.svg(), encoding="utf-8")
    except OSError as e:
        raise BadInput(f"cannot write the profile plot {path}: {e.strerror}") from None
    err.write(f"profile plot: {path}\n")
