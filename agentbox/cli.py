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
@click.option("--env", "env_spec", metavar="none|accept|SPEC", help="The environment: none (actions fail), accept (actions succeed), module:Class or file.py:Class.")
@click.option("--scenario", help="For a model folder: the scenario to run (a name in its scenarios/ folder).")
@click.option("--max-cycles", type=click.IntRange(min=0), help="Stop after this many rounds (one cycle per agent).")
@click.option("--seed", type=int, help="Seed for the environment's random choices.")
@click.option("--selection", type=click.Choice(["jason", "priority", "authors"]), help="Selection functions: jason (Jason's defaults), priority (Agent in a Box, by trigger), authors (Agent in a Box as the authors' code matches categories, by functor only). Default: priority when the program has behaviour category beliefs, else jason.")
@click.option("--realtime", is_flag=True, help="Make .wait use the wall clock (default: a logical clock, so runs are reproducible).")
@click.option("--log-actions", is_flag=True, help="Print each action executed as [agent] ACTION: term.")
@click.option("--verbose", "-v", is_flag=True, help="Print, per cycle, the event, plan, intention and actions (on stderr).")
@click.option("--trace", "trace_file", type=click.Path(dir_okay=False, writable=True), help="Write the run as a JSON trace.")
@click.option("--async", "asynchronous", is_flag=True, help="Run the environment in its own thread, decoupled from the agents.")
@click.option("--no-grid", is_flag=True, help="For a model folder: logs only, no drawing of the world.")
@click.option("-I", "--include-path", "include_path", multiple=True, type=click.Path(file_okay=False), help="Another directory to search for included files.")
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
    )
    sys.exit(code)


def main(argv: list[str] | None = None) -> Any:
    """Entry point: run the command, turning user mistakes into one-line messages."""
    try:
        return cli.main(args=argv, prog_name="agentbox", standalone_mode=False)
    except click.exceptions.Exit as e:
        return sys.exit(e.exit_code)
    except click.exceptions.Abort:
        click.echo("agentbox: interrupted", err=True)
        return sys.exit(130)
    except click.ClickException as e:
        e.show()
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
