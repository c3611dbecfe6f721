"""The ``agentbox`` command: a thin layer over the Python API.

Exit status: 0 success, 1 the run or check found a problem (see each command), 2 bad input (a
syntax error, a missing file, a bad option) reported in one line, 3 an incomplete check, 70 an
internal error (a bug in agentbox; set AGENTBOX_DEBUG=1 for the traceback).
"""

from __future__ import annotations

import json
import os
import sys
from typing import Any, NoReturn

import click

from agentbox.errors import BadInput
from agentbox.lang.errors import AgentSpeakSyntaxError
from agentbox.semantics.selection import SELECTIONS, selections_help

EXIT_OK = 0
EXIT_PROBLEM = 1
EXIT_BAD_INPUT = 2
EXIT_INCOMPLETE = 3
EXIT_INTERNAL = 70


def fail(message: str) -> NoReturn:
    raise BadInput(message)


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="agentbox")
def cli() -> None:
    """Run and verify BDI agents written in AgentSpeak (the Jason dialect)."""


@cli.command()
@click.argument("file", type=click.Path(dir_okay=False))
@click.option("--json", "as_json", is_flag=True, help="Print the AST as JSON.")
@click.option(
    "-I",
    "--include-path",
    "include_path",
    multiple=True,
    type=click.Path(file_okay=False),
    help="Another directory to search for included files.",
)
def parse(file: str, as_json: bool, include_path: tuple[str, ...]) -> None:
    """Parse FILE.asl and print it as canonical AgentSpeak (or as JSON)."""
    from agentbox.lang.parser import parse_file
    from agentbox.lang.printer import print_program

    program = parse_file(file, include_path)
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
    type=click.Path(dir_okay=False, writable=True),
    help="Write the run as a JSON trace.",
)
@click.option(
    "--async",
    "asynchronous",
    is_flag=True,
    help="Run the environment in its own thread, decoupled from the agents.",
)
@click.option(
    "--no-grid", is_flag=True, help="For a model folder: logs only, no drawing of the world."
)
@click.option(
    "-I",
    "--include-path",
    "include_path",
    multiple=True,
    type=click.Path(file_okay=False),
    help="Another directory to search for included files.",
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
    no_grid: bool,
    include_path: tuple[str, ...],
) -> None:
    """Run agents: .asl files (name=file.asl names one), a .mas2j project, or a model folder.

    Each .print appears as "[agent] text", as in Jason's console. Exit status 0 when the run
    ends normally, 1 when an agent had an error no plan handled, 2 on bad input.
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
        grid=not no_grid,
        include_path=list(include_path),
        stats=stats,
    )
    sys.exit(code)


@cli.command()
@click.argument("model", type=click.Path(file_okay=False))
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
    type=click.Path(dir_okay=False),
    help="The .props file (default: properties/MODEL.props).",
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
    "--json", "as_json", is_flag=True, help="Print the results, with counterexamples, as JSON."
)
@click.option(
    "--trace",
    "trace_file",
    type=click.Path(dir_okay=False),
    help="Write the counterexample as a JSON trace (one file per violated property).",
)
@click.option(
    "--html",
    "html_file",
    type=click.Path(dir_okay=False),
    help="Write a self-contained HTML viewer of the counterexample.",
)
@click.option(
    "--no-grid", is_flag=True, help="Do not draw the world at each step of a counterexample."
)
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
    as_json: bool,
    trace_file: str | None,
    html_file: str | None,
    no_grid: bool,
    quiet: bool,
) -> None:
    """Check properties of a model's agent over every behaviour its scenario allows.

    Prints a table of verdicts and, for each violated property, a counterexample in AgentSpeak
    terms. Exit status 0 when every property holds, 1 when one is violated, 2 on bad input, 3
    when a check stopped at a limit (incomplete) and none is violated.
    """
    from agentbox.verify.commands import check_command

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
            as_json=as_json,
            trace_file=trace_file,
            html_file=html_file,
            world=not no_grid,
            progress=not quiet,
        )
    )


@cli.command()
@click.argument("trace", type=click.Path(dir_okay=False))
@click.option("--quiet", "-q", is_flag=True, help="Only the verdict line.")
def replay(trace: str, quiet: bool) -> None:
    """Replay a trace: a counterexample of check on the runtime (forcing the recorded
    environment outcomes), or a run of a model folder in the checker.

    Exit status 0 when every step does what the trace says, 1 at the first step that does not.
    """
    from agentbox.verify.replay import replay_command

    sys.exit(replay_command(trace, quiet=quiet))


def main(argv: list[str] | None = None) -> Any:
    """Entry point: run the command, turning user mistakes into one-line messages."""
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
    except KeyboardInterrupt:
        click.echo("agentbox: interrupted", err=True)
        return sys.exit(130)
    except BrokenPipeError:
        # The reader went away (e.g. `agentbox run ... | head`): not an error of ours.
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return sys.exit(EXIT_OK)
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
