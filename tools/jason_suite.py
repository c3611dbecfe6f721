"""Run Jason's own AgentSpeak test suite under agentbox, as Jason runs it, and print its summary.

    .venv/bin/python tools/jason_suite.py PATH [--timeout SECONDS] [--log FILE]

PATH is a checkout of Jason (github.com/jason-lang/jason: the suite is
``jason-interpreter/src/test/jason``), its ``jason-interpreter`` folder, or the suite's folder
itself (``unit_tests.mas2j``, ``inc/``, ``asl/``; e.g. ``third_party/jason-suite``). The suite is
Jason's code and is not part of agentbox: fetch it to a folder outside version control.

Jason runs it from ``jason-interpreter/`` (``RunLocalMAS src/test/jason/unit_tests.mas2j``),
so the project's paths (``aslSourcePath: "src/test/jason/inc"``, the test manager's
``create_tester_agents("./src/test/jason", ...)``) are relative to that folder; given the
suite's folder alone, a temporary folder gives it that layout (``src/test/jason`` a link to it).
``$jasonJar/test/jason/inc/...`` includes read the suite's ``inc/`` (the folder standing for
Jason's jar is ``src/``, through ``AGENTBOX_JASON_JAR``).

The last line printed is the test manager's own: ``#N tests executed, #P PASSED and #F
failed.`` (Jason 3.3: ``#468 tests executed, #468 PASSED and #0 failed.``), or ``... #F
FAILED.`` when some test failed. Exit status 0 when the suite passed, 1 when it did not or its
summary never came, 2 on bad input.
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

__all__ = ["SUMMARY", "find_suite", "main", "run_suite"]

SUMMARY = re.compile(
    r"#(\d+) tests executed, #(\d+) (?:passed|PASSED) and #(\d+) (?:failed|FAILED)\."
)
AGENTBOX = Path(__file__).resolve().parent.parent


def find_suite(path: Path) -> Path | None:
    """The suite's folder (the one with ``unit_tests.mas2j``) in a Jason checkout, its
    ``jason-interpreter`` folder, or the folder itself; None when there is none."""
    for candidate in (
        path,
        path / "src" / "test" / "jason",
        path / "jason-interpreter" / "src" / "test" / "jason",
    ):
        if (candidate / "unit_tests.mas2j").is_file() and (candidate / "inc").is_dir():
            return candidate
    return None


def run_suite(suite: Path, timeout: float = 1800.0) -> tuple[int, str]:
    """Run the suite as Jason does; the exit status of ``agentbox run`` and its output
    (stdout and stderr together)."""
    suite = suite.resolve()
    with tempfile.TemporaryDirectory(prefix="jason-suite-") as tmp:
        if suite.parts[-3:] == ("src", "test", "jason"):
            home = suite.parent.parent.parent  # jason-interpreter/
        else:
            home = Path(tmp)
            (home / "src" / "test").mkdir(parents=True)
            (home / "src" / "test" / "jason").symlink_to(suite, target_is_directory=True)
        env = dict(os.environ, AGENTBOX_JASON_JAR=str(home / "src"))
        env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(AGENTBOX), env.get("PYTHONPATH")]))
        launch = "import sys; from agentbox.cli import main; sys.exit(main())"
        cmd = [sys.executable, "-c", launch, "run", "src/test/jason/unit_tests.mas2j"]
        try:
            done = subprocess.run(
                cmd,
                cwd=home,
                env=env,
                capture_output=True,
                text=True,
                timeout=timeout,
                check=False,
            )
        except subprocess.TimeoutExpired as e:
            out = (e.stdout or b"").decode() if isinstance(e.stdout, bytes) else (e.stdout or "")
            return 124, out + f"\njason_suite: timed out after {timeout:.0f} s\n"
        return done.returncode, done.stdout + done.stderr


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("path", type=Path, help="a Jason checkout or the suite's folder")
    parser.add_argument("--timeout", type=float, default=1800.0, help="seconds (default 1800)")
    parser.add_argument("--log", type=Path, help="write the whole run's output to this file")
    args = parser.parse_args(argv)
    suite = find_suite(args.path)
    if suite is None:
        print(f"jason_suite: no Jason test suite (unit_tests.mas2j, inc/) in {args.path}")
        return 2
    status, output = run_suite(suite, args.timeout)
    if args.log is not None:
        args.log.write_text(output, encoding="utf-8")
    summary = None
    for line in output.splitlines():
        if SUMMARY.search(line):
            summary = line
        elif not line.startswith("[self_tester]") and ("NOT ACHIEVED" in line or "FAILED!" in line):
            print(line)
    if summary is None:
        print(output[-2000:])
        print(f"jason_suite: the suite ended without its summary (agentbox exit status {status})")
        return 1
    print(summary.split("] ", 1)[-1])
    m = SUMMARY.search(summary)
    assert m is not None
    return 0 if m.group(3) == "0" and "PASSED" in summary else 1


if __name__ == "__main__":
    sys.exit(main())
