"""Compile the reasoning cycle's hot modules (``agentbox.native.MODULES``) with mypyc, in place.

    python tools/compile_native.py          # build the extensions beside their sources
    python tools/compile_native.py --clean  # remove them (back to pure Python)

Without mypyc or a C compiler this says so and exits 0: the pure-Python modules are used, as
they are wherever an extension is older than its source (``agentbox.native``). A build that
fails with both present exits 1, since that is a bug to fix, not a machine to live with.
setuptools' ``setup()`` is not called (it would read pyproject.toml's [project] table, which
an older setuptools rejects); mypy's own configuration, [tool.mypy], is read as usual.
"""

from __future__ import annotations

import os
import shutil
import sys
import sysconfig
from pathlib import Path

from agentbox.native import GROUP, MODULES, ROOT, extension, source, stale


def clean() -> int:
    """Remove every built extension and the group's library (named like a module beside them)."""
    removed = 0
    for m in (*MODULES, GROUP + "__mypyc"):
        so = extension(m)
        while so is not None:
            so.unlink()
            removed += 1
            so = extension(m)
    return removed


def missing() -> str | None:
    """Why this machine cannot compile, or None."""
    try:
        import mypyc.build  # noqa: F401  (only tried here: it is a build tool)
    except ImportError:
        return "mypyc is not installed (pip install mypy)"
    compiler = os.environ.get("CC") or str(sysconfig.get_config_var("CC") or "cc").split()[0]
    if shutil.which(compiler) is None:
        return f"no C compiler ({compiler})"
    include = Path(sysconfig.get_paths()["include"]) / "Python.h"
    if not include.exists():
        return f"no Python headers ({include}; Debian: python3-dev)"
    return None


def build() -> int:
    from mypyc.build import mypycify
    from setuptools import Distribution  # type: ignore[import-untyped]

    os.chdir(ROOT)  # mypyc names modules by their paths from here
    paths = [str(source(m).relative_to(ROOT)) for m in MODULES]
    dist = Distribution(
        {"name": "agentbox-native", "ext_modules": mypycify(paths, group_name=GROUP)}
    )
    dist.script_args = ["--quiet", "build_ext", "--inplace"]
    dist.parse_command_line()
    dist.run_commands()
    for m in MODULES:  # a module's small shim may be copied with the date of an older build
        so = extension(m)
        if so is not None:
            os.utime(so)
    return len(paths)


def main(argv: list[str]) -> int:
    if "--clean" in argv:
        print(f"compile_native: {clean()} extensions removed; the pure-Python modules are used")
        return 0
    if all(extension(m) is not None for m in MODULES) and not stale():
        print(f"compile_native: the {len(MODULES)} compiled modules are up to date")
        return 0
    why = missing()
    if why is not None:
        print(f"compile_native: not compiled, {why}; the pure-Python modules are used")
        return 0
    try:
        n = build()
    except (Exception, SystemExit) as e:  # setuptools reports a failed compile as SystemExit
        clean()
        print(f"compile_native: the build failed ({e}); extensions removed", file=sys.stderr)
        return 1
    print(f"compile_native: {n} modules compiled")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
