"""The ``agentbox`` command: a thin layer over the Python API.

Exit status: 0 success, 1 the run or check found a problem (see each command), 2 bad input (a
syntax error, a missing file, a bad option) reported in one line, 3 an incomplete check, 70 an
internal error (a bug in agentbox; set AGENTBOX_DEBUG=1 for the traceback).
"""

from __future__ import annotations

import io
import json
import os
import sys
from collections.abc import Callable
from typing import Any, NoReturn, TypeVar

import click

from agentbox.errors import BadInput, UserCodeFailed
from agentbox.lang.errors import AgentSpeakSyntaxError
from agentbox.semantics.selection import SELECTIONS, selections_help

EXIT_OK = 0
EXIT_PROBLEM = 1
EXIT_BAD_INPUT = 2
EXIT_INCOMPLETE = 3
EXIT_INTERNAL = 70

# Terms, formulas and sums are processed recursively (about four Python frames per level of
# nesting): this lets terms a few thousand levels deep be printed, stored and unified. Deeper
# ones end the command with a one-line error (exit 1) instead of an internal error.
RECURSION_LIMIT = 20_000


def fail(message: str) -> NoReturn:
    raise BadInput(message)


class Place(click.Path):
    """A path option or argument whose file-for-folder mistakes read as one clear line
    (``hello.asl: a file, not a model folder ...``) instead of click's "Directory 'hello.asl'
    is a file."."""

    def __init__(self, what: str, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self.what = what

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None) -> Any:
        if isinstance(value, str):
            if self.exists and not os.path.exists(value):
                raise BadInput(f"{value}: no such {'file' if self.file_okay else 'folder'}")
            if not self.file_okay and os.path.isfile(value):
                raise BadInput(f"{value}: a file, not {self.what}")
            if not self.dir_okay and os.path.isdir(value):
                raise BadInput(f"{value}: a folder, not {self.what}")
        return super().convert(value, param, ctx)


INCLUDE_FOLDER = Place("a folder to search for included files", file_okay=False)
A_FILE = Place("a file", dir_okay=False)

F = TypeVar("F", bound=Callable[..., Any])


def include_path_option(text: str) -> Callable[[F], F]:
    """``-I/--include-path DIR`` (repeatable), as every command that reads programs takes it."""
    return click.option(
        "-I", "--include-path", "include_path", multiple=True, type=INCLUDE_FOLDER, help=text
    )


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="agentbox")
def cli() -> None:
    """Run and verify BDI agents written in AgentSpeak (the Jason dialect)."""


@cli.command()
@click.argument("file", type=Place("an AgentSpeak file", dir_okay=False, exists=True))
@click.option("--json", "as_json", is_flag=True, help="Print the AST as JSON.")
@include_path_option("Another directory to search for included files.")
@click.option("--quiet", "-q", is_flag=True, help="Print nothing: only check that FILE parses.")
def parse(file: str, as_json: bool, include_path: tuple[str, ...], quiet: bool) -> None:
    """Parse FILE.asl and print it as canonical AgentSpeak (or as JSON).

    Exit status 0 when FILE parses, 2 on bad input (a syntax error, as file:line:col: message,
    or a missing file), 70 on an internal error (a bug).
    """
    from agentbox.lang.parser import parse_file
    from agentbox.lang.printer import print_program

    program = parse_file(file, include_path)
    if quiet:
        return
    if as_json:
        from agentbox.lang.serialize import to_json

        click.echo(json.dumps(to_json(program), indent=2))
    else:
        click.echo(print_program(program), nl=False)


@cli.command(context_settings={"ignore_unknown_options": False})
@click.argument("targets", nargs=-1, required=True)
@click.option(
    "--env",
    "env_spec",
    metavar="none|accept|SPEC",
    help="The environment: none (actions fail), accept (actions succeed), module:Class or file.py:Class.",
)
@click.option(
    "--scenario", help="For a model folder: the scenario to run (a name in its scenarios/ folder)."
)
@click.option(
    "--max-cycles",
    type=click.IntRange(min=0),
    help="Stop after this many rounds (one cycle per agent that has something to do).",
)
@click.option("--seed", type=int, help="Seed for the environment's random choices.")
@click.option(
    "--selection",
    type=click.Choice(list(SELECTIONS)),
    help=f"Selection functions: {selections_help()}. Default: priority when the program has behaviour category beliefs, else jason.",
)
@click.option(
    "--realtime",
    is_flag=True,
    help="Make .wait use the wall clock (default: a logical clock, so runs are reproducible).",
)
@click.option(
    "--log-actions", is_flag=True, help="Print each action executed as [agent] ACTION: term."
)
@click.option(
    "--verbose",
    "-v",
    is_flag=True,
    help="Print, per cycle, the event, plan, intention and actions (on stderr).",
)
@click.option(
    "--stats",
    is_flag=True,
    help="At the end, print the rounds and reasoning cycles run (on stderr), as -v does.",
)
@click.option(
    "--trace",
    "trace_file",
    type=Place("a file", dir_okay=False, writable=True),
    help="Write the run as a JSON trace.",
)
@click.option(
    "--async",
    "asynchronous",
    is_flag=True,
    help="Run the environment in its own thread, decoupled from the agents.",
)
@click.option(
    "--no-world", is_flag=True, help="For a model folder: logs only, no drawing of the world."
)
@click.option("--no-grid", is_flag=True, hidden=True, deprecated="use --no-world")
@include_path_option("Another directory to search for included files.")
@click.option(
    "--quiet",
    "-q",
    is_flag=True,
    help="For a model folder: only the agent's own output (no world, log or closing lines).",
)
@click.option(
    "--profile",
    "profile_file",
    type=click.Path(dir_okay=False),
    metavar="FILE.svg",
    help="Time each reasoning cycle's sensing, deliberating and acting: a table on stderr "
    "and a plot of the shares per agent in FILE.svg.",
)
@click.option(
    "--agent",
    "agent_file",
    type=Place("a file", dir_okay=False),
    help="For a model folder: run this agent program instead of the folder's agent.asl.",
)
def run(
    targets: tuple[str, ...],
    env_spec: str | None,
    scenario: str | None,
    max_cycles: int | None,
    seed: int | None,
    selection: str | None,
    realtime: bool,
    log_actions: bool,
    verbose: bool,
    stats: bool,
    trace_file: str | None,
    asynchronous: bool,
    no_world: bool,
    no_grid: bool,
    include_path: tuple[str, ...],
    quiet: bool,
    profile_file: str | None,
    agent_file: str | None,
) -> None:
    """Run agents: .asl files (name=file.asl names one), a .mas2j project, or a model folder.

    Each .print appears as "[agent] text", as in Jason's console. Exit status 0 when the run
    ends normally (a model folder: its mission completed), 1 when an agent had an error no
    plan handled, 2 on bad input, 70 on an internal error (a bug), 130 on Ctrl-C.
    """
    from agentbox.runtime.commands import run_command

    code = run_command(
        list(targets),
        env_spec=env_spec,
        scenario=scenario,
        max_cycles=max_cycles,
        seed=seed,
        selection=selection,
        realtime=realtime,
        log_actions=log_actions,
        verbose=verbose,
        trace_file=trace_file,
        asynchronous=asynchronous,
        world=not (no_world or no_grid),
        include_path=list(include_path),
        stats=stats,
        quiet=quiet,
        profile_file=profile_file,
        agent_file=agent_file,
    )
    sys.exit(code)


@cli.command()
@click.argument(
    "model",
    type=Place(
        "a model folder (a folder with a model.py; agentbox run runs .asl files)",
        file_okay=False,
    ),
)
@click.option(
    "--scenario", help="The scenario (a name in the model's scenarios/ folder, or a .toml file)."
)
@click.option(
    "--property",
    "-p",
    "properties",
    multiple=True,
    metavar="NAME",
    help="A property of the model's .props file (repeatable).",
)
@click.option("--all", "every", is_flag=True, help="Every property of the model's .props file.")
@click.option(
    "--ltl", metavar="FORMULA", help="An ad-hoc formula over the property atoms and patterns."
)
@click.option(
    "--props",
    "props_file",
    type=A_FILE,
    help="The .props file (default: MODEL.props in the model folder).",
)
@click.option(
    "--fair-weak",
    multiple=True,
    metavar="LABEL",
    help="Assume weak fairness on transitions whose label matches (repeatable; * and ? allowed).",
)
@click.option(
    "--fair-strong",
    multiple=True,
    metavar="LABEL",
    help="Assume strong fairness on transitions whose label matches (repeatable).",
)
@click.option(
    "--selection",
    type=click.Choice(list(SELECTIONS)),
    help="The selection under test (default: the agent's, as for run).",
)
@click.option(
    "--intentions",
    type=click.Choice(["selection", "any"]),
    default="selection",
    show_default=True,
    help="any: also explore every intention the scheduler could pick.",
)
@click.option(
    "--max-states",
    type=click.IntRange(min=1),
    help="Stop (verdict incomplete) after this many states.",
)
@click.option(
    "--time-limit",
    type=click.FloatRange(min=0, min_open=True),
    metavar="SECONDS",
    help="Stop (verdict incomplete) after this long, per property.",
)
@click.option(
    "--memory-limit",
    metavar="SIZE",
    help="Stop (verdict incomplete) when the process holds this much memory, e.g. 8G or 500M "
    "(default: 75% of the memory available at start).",
)
@click.option(
    "--workers",
    type=click.IntRange(min=1),
    default=1,
    show_default=True,
    help="Explore in this many processes (safety properties; liveness runs in one).",
)
@click.option(
    "--cluster",
    metavar="ADDRESS",
    help="Explore on a Ray cluster (agentbox[cluster]): its address, or auto for a local one.",
)
@click.option(
    "--checkpoint",
    metavar="DIR",
    help="Write the search's frontier and visited set to DIR periodically (one folder per "
    "property).",
)
@click.option(
    "--checkpoint-every",
    type=click.FloatRange(min=0, min_open=True),
    default=60.0,
    show_default=True,
    metavar="SECONDS",
    help="How often --checkpoint writes.",
)
@click.option("--resume", metavar="DIR", help="Continue the checks checkpointed in DIR.")
@click.option(
    "--fingerprints",
    is_flag=True,
    help="Keep a 64-bit fingerprint per state instead of the state (far less memory; "
    "counterexamples rebuilt by re-executing, with a small chance of a missed state).",
)
@click.option(
    "--reduction",
    is_flag=True,
    help="Merge reasoning steps that change no atom of the property into the next state (a "
    "stutter reduction: fewer states, same verdicts; ignored for X and fairness).",
)
@click.option(
    "--random-walks",
    type=click.IntRange(min=1),
    metavar="N",
    help="Instead of the exhaustive search, N seeded random walks (verdict incomplete unless "
    "a violation is found).",
)
@click.option(
    "--depth",
    "walk_depth",
    type=click.IntRange(min=1),
    default=100,
    show_default=True,
    help="The length of each random walk.",
)
@click.option("--seed", type=int, default=0, show_default=True, help="The random walks' seed.")
@click.option(
    "--json", "as_json", is_flag=True, help="Print the results, with counterexamples, as JSON."
)
@click.option(
    "--trace",
    "trace_file",
    type=A_FILE,
    help="Write the counterexample as a JSON trace (one file per violated property).",
)
@click.option(
    "--html",
    "html_file",
    type=A_FILE,
    help="Write a self-contained HTML viewer of the counterexample.",
)
@click.option(
    "--no-world", is_flag=True, help="Do not draw the world at each step of a counterexample."
)
@click.option("--no-grid", is_flag=True, hidden=True, deprecated="use --no-world")
@click.option(
    "--agent",
    "agent_file",
    type=Place("a file", dir_okay=False),
    help="Check this agent program instead of the model folder's agent.asl.",
)
@include_path_option("Another directory to search for the agent's included files.")
@click.option("--quiet", "-q", is_flag=True, help="No progress lines on stderr.")
def check(
    model: str,
    scenario: str | None,
    properties: tuple[str, ...],
    every: bool,
    ltl: str | None,
    props_file: str | None,
    fair_weak: tuple[str, ...],
    fair_strong: tuple[str, ...],
    selection: str | None,
    intentions: str,
    max_states: int | None,
    time_limit: float | None,
    memory_limit: str | None,
    workers: int,
    cluster: str | None,
    checkpoint: str | None,
    checkpoint_every: float,
    resume: str | None,
    fingerprints: bool,
    reduction: bool,
    random_walks: int | None,
    walk_depth: int,
    seed: int,
    as_json: bool,
    trace_file: str | None,
    html_file: str | None,
    no_world: bool,
    no_grid: bool,
    agent_file: str | None,
    include_path: tuple[str, ...],
    quiet: bool,
) -> None:
    """Check properties of a model's agent over every behaviour its scenario allows.

    Prints a table of verdicts and, for each violated property, a counterexample in AgentSpeak
    terms. Exit status 0 when every property holds, 1 when one is violated, 2 on bad input, 3
    when a check stopped at a limit (incomplete) and none is violated, 70 on an internal error
    (a bug), 130 on Ctrl-C (after the verdicts found so far: each row is printed as soon as
    its property is checked). A property that holds only vacuously (a part of it never
    mattered) has the verdict vacuous, with exit status 0 and a warning.
    """
    from agentbox.verify.commands import check_command, with_hash_seed

    if checkpoint is not None or resume is not None:
        with_hash_seed(resume)  # fingerprints in checkpoints are hashes: one seed throughout
    sys.exit(
        check_command(
            model,
            scenario=scenario,
            properties=list(properties),
            every=every,
            ltl=ltl,
            props_file=props_file,
            fair_weak=list(fair_weak),
            fair_strong=list(fair_strong),
            selection=selection,
            intentions=intentions,
            max_states=max_states,
            time_limit=time_limit,
            memory_limit=memory_limit,
            workers=workers,
            cluster=cluster,
            checkpoint=checkpoint,
            checkpoint_every=checkpoint_every,
            resume=resume,
            fingerprints=fingerprints,
            reduction=reduction,
            random_walks=random_walks,
            walk_depth=walk_depth,
            seed=seed,
            as_json=as_json,
            trace_file=trace_file,
            html_file=html_file,
            world=not (no_world or no_grid),
            agent_file=agent_file,
            include_path=list(include_path),
            progress=not quiet,
        )
    )


@cli.command()
@click.argument("trace", type=A_FILE)
@click.option("--quiet", "-q", is_flag=True, help="Only the verdict line.")
def replay(trace: str, quiet: bool) -> None:
    """Replay a trace: a counterexample of check on the runtime (forcing the recorded
    environment outcomes), or a run of a model folder in the checker.

    Exit status 0 when every step does what the trace says, 1 at the first step that does
    not, 2 on bad input (a file that is not a trace), 70 on an internal error (a bug), 130 on
    Ctrl-C.
    """
    from agentbox.verify.replay import replay_command

    sys.exit(replay_command(trace, quiet=quiet))


@cli.command()
@click.argument("targets", nargs=-1, required=True)
@click.option("--json", "as_json", is_flag=True, help="Print the findings (and report) as JSON.")
@click.option("--select", metavar="CODES", help="Only these codes or prefixes (AB1,AB201).")
@click.option("--ignore", metavar="CODES", help="Leave out these codes or prefixes.")
@click.option(
    "--report", is_flag=True, help="Also print the structure report (plans per trigger, metrics)."
)
@click.option(
    "--dot",
    "dot_file",
    type=A_FILE,
    help="Write the plan graph (trigger -> subgoals) as DOT.",
)
@include_path_option("Another directory to search for included files.")
@click.option("--quiet", "-q", is_flag=True, help="Print nothing: the exit status tells.")
def lint(
    targets: tuple[str, ...],
    as_json: bool,
    select: str | None,
    ignore: str | None,
    report: bool,
    dot_file: str | None,
    include_path: tuple[str, ...],
    quiet: bool,
) -> None:
    """Check agents (FILE.asl, PROJECT.mas2j or a model folder) without running them: names,
    plan contexts (with z3), behaviour priorities. See docs/lint.md for every code.

    Exit status 0 when clean (information only), 1 when there are warnings, 2 on bad input
    (a file that does not parse), 70 on an internal error (a bug), 130 on Ctrl-C.
    """
    from agentbox.lint.run import lint_command

    sys.exit(
        lint_command(
            list(targets),
            select=select,
            ignore=ignore,
            json_output=as_json,
            report=report,
            dot_file=dot_file,
            include_path=list(include_path),
            out=io.StringIO() if quiet else sys.stdout,
        )
    )


@cli.command()
@click.argument("target")
@click.option(
    "--ros",
    "version",
    type=click.Choice(["1", "2"]),
    default="1",
    show_default=True,
    help="ROS 1 (rospy, ROS_MASTER_URI) or ROS 2 (DDS through cyclonedds, ROS_DOMAIN_ID).",
)
@click.option("--scenario", help="For a model folder: the scenario its world node runs.")
@click.option(
    "--selection",
    type=click.Choice(list(SELECTIONS)),
    help="Selection functions (default: the agent's, as for run).",
)
@click.option("--max-cycles", type=click.IntRange(min=0), help="Stop after this many rounds.")
@click.option(
    "--duration",
    type=click.FloatRange(min=0),
    metavar="SECONDS",
    help="End once the agents are idle after this long (default: run until Ctrl-C or .stopMAS).",
)
@click.option(
    "--period",
    type=click.FloatRange(min=0.001),
    default=0.01,
    show_default=True,
    metavar="SECONDS",
    help="The clock of the runner's environment thread (and of a model's world node).",
)
@click.option(
    "--settle",
    type=click.IntRange(min=0),
    metavar="N",
    help="After an action, wait for N more snapshots before its result (default: 2 with a "
    "model's world node, 0 as SAVI otherwise).",
)
@click.option("--seed", type=int, help="Seed for a model world's random choices.")
@click.option("--log-actions", is_flag=True, help="Print each action as [agent] ACTION: term.")
@click.option(
    "--manifest",
    type=A_FILE,
    metavar="FILE.toml",
    help="Map actions and percepts to topics and message types (docs/ros.md) instead of "
    "SAVI's perceptions/actions.",
)
@click.option(
    "--profile",
    "profile_file",
    type=click.Path(dir_okay=False),
    metavar="FILE.svg",
    help="The reasoning profile, as run --profile.",
)
@click.option(
    "--quiet",
    "-q",
    is_flag=True,
    help="Only the agent's own output: no notes on waiting for topics, no closing lines.",
)
def ros(
    target: str,
    version: str,
    scenario: str | None,
    selection: str | None,
    max_cycles: int | None,
    duration: float | None,
    period: float,
    settle: int | None,
    seed: int | None,
    log_actions: bool,
    manifest: str | None,
    profile_file: str | None,
    quiet: bool,
) -> None:
    """Run agents (AGENT.asl, PROJECT.mas2j or a model folder) with ROS topics as their
    environment: SAVI ROS BDI's perceptions, actions, inbox and outbox (std_msgs/String).

    A model folder's world runs as a ROS node of its own. Exit status 0 when the run ends
    normally (a model folder: its mission completed), 1 when an agent had an error no plan
    handled, 2 on bad input, 70 on an internal error (a bug), 130 on Ctrl-C or SIGTERM. See
    docs/ros.md.
    """
    from agentbox.ros.command import ros_command
    from agentbox.runtime.commands import chosen_selection

    sys.exit(
        ros_command(
            target,
            ros=int(version),
            scenario=scenario,
            selection=chosen_selection(selection),
            max_cycles=max_cycles,
            duration=duration,
            period=period,
            settle=settle,
            seed=seed,
            log_actions=log_actions,
            manifest=manifest,
            profile_file=profile_file,
            quiet=quiet,
        )
    )


def main(argv: list[str] | None = None) -> Any:
    """Entry point: run the command, turning user mistakes into one-line messages."""
    sys.setrecursionlimit(max(sys.getrecursionlimit(), RECURSION_LIMIT))
    for stream in (sys.stdout, sys.stderr):  # what the terminal cannot show: escaped
        if isinstance(stream, io.TextIOWrapper) and stream.errors == "strict":
            stream.reconfigure(errors="backslashreplace")
    try:
        return cli.main(args=argv, prog_name="agentbox", standalone_mode=False)
    except click.exceptions.Exit as e:
        return sys.exit(e.exit_code)
    except click.exceptions.Abort:
        click.echo("agentbox: interrupted", err=True)
        return sys.exit(130)
    except click.UsageError as e:
        command = e.ctx.command_path if e.ctx is not None else "agentbox"
        click.echo(f"agentbox: {e.format_message()} (see {command} --help)", err=True)
        return sys.exit(EXIT_BAD_INPUT)
    except click.ClickException as e:
        click.echo(f"agentbox: {e.format_message()}", err=True)
        return sys.exit(EXIT_BAD_INPUT)
    except AgentSpeakSyntaxError as e:
        click.echo(str(e), err=True)
        return sys.exit(EXIT_BAD_INPUT)
    except SystemExit:
        raise
    except BadInput as e:
        click.echo(f"agentbox: {e}", err=True)
        return sys.exit(EXIT_BAD_INPUT)
    except UserCodeFailed as e:
        click.echo(f"agentbox: {e}", err=True)
        return sys.exit(EXIT_PROBLEM)
    except KeyboardInterrupt:
        click.echo("agentbox: interrupted", err=True)
        return sys.exit(130)
    except RecursionError:
        click.echo(
            "agentbox: a term or formula is nested too deeply to process "
            f"(more than about {RECURSION_LIMIT // 4} levels)",
            err=True,
        )
        return sys.exit(EXIT_PROBLEM)
    except MemoryError:
        click.echo("agentbox: out of memory (the input is too large to process)", err=True)
        return sys.exit(EXIT_BAD_INPUT)
    except BrokenPipeError:
        # The reader went away (e.g. `agentbox run ... | head`): not an error of ours.
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return sys.exit(EXIT_OK)
    except OSError as e:  # a path the system refuses (too long, not permitted...): the user's
        name = str(e.filename) if e.filename is not None else ""
        shown = name if len(name) <= 80 else name[:77] + "..."
        where = f": {shown}" if shown else ""
        click.echo(f"agentbox: {e.strerror or type(e).__name__}{where}", err=True)
        return sys.exit(EXIT_BAD_INPUT)
    except Exception as e:
        if os.environ.get("AGENTBOX_DEBUG"):
            raise
        click.echo(
            f"agentbox: internal error: {type(e).__name__}: {e} "
            "(this is a bug; set AGENTBOX_DEBUG=1 to see where)",
            err=True,
        )
        return sys.exit(EXIT_INTERNAL)


if __name__ == "__main__":
    main()
