"""The modules compiled to C for speed (mypyc), and the guard that keeps them true to their source.

``tools/compile_native.py`` (``make native``) compiles the reasoning cycle's hot modules in
place, and Python then imports the extension beside each ``.py`` instead of the source. The
source stays the definition: where any extension is older than its source (an edit, a
checkout), or ``AGENTBOX_PURE_PYTHON=1`` is set (to profile, or to test the pure-Python
path), every one of these modules is imported from its source instead. All or none, because
compiled modules call each other directly, not through the module objects.
"""

from __future__ import annotations

import importlib.machinery
import importlib.util
import os
import sys
from collections.abc import Sequence
from importlib.abc import MetaPathFinder
from importlib.machinery import ModuleSpec
from pathlib import Path
from types import ModuleType

__all__ = [
    "MODULES",
    "ROOT",
    "compiled",
    "extension",
    "let_signals_in",
    "source",
    "stale",
    "use_sources",
]

ROOT = Path(__file__).resolve().parent.parent

# the hot path of a reasoning cycle (issue 13). Not the persistent maps, the belief base, the
# selections or perception: compiled, a cycle on a 60x60 grid runs seconds of compiled code
# without a pause for a signal (a time limit's timer); the logic engine pauses (let_signals_in)
MODULES = (
    "agentbox.lang.ast",
    "agentbox.semantics.rules",
    "agentbox.semantics.literals",
    "agentbox.semantics.cycle",
    "agentbox.semantics.compile",
    "agentbox.semantics.step",
    "agentbox.semantics.state",
    "agentbox.semantics.program",
    "agentbox.runtime.runner",
    "agentbox.runtime.agent",
    "agentbox.semantics.terms",
    "agentbox.semantics.logic",
)

# the library that holds the compiled code of all of them (mypyc's group, named at the build)
GROUP = "agentbox.native"


def source(module: str, root: Path = ROOT) -> Path:
    """The ``.py`` file of one of :data:`MODULES`."""
    return root.joinpath(*module.split(".")).with_suffix(".py")


def extension(module: str, root: Path = ROOT) -> Path | None:
    """The compiled extension built beside the module's source, if there is one."""
    py = source(module, root)
    for suffix in importlib.machinery.EXTENSION_SUFFIXES:
        so = py.with_suffix(suffix)
        if so.exists():
            return so
    return None


def stale(root: Path = ROOT) -> list[str]:
    """The modules whose extension is older than their source, or missing while others are
    built (a partial build); none when nothing is built."""
    built = {m: extension(m, root) for m in MODULES}
    if not any(built.values()):
        return []
    return [
        m
        for m, so in built.items()
        if so is None or so.stat().st_mtime < source(m, root).stat().st_mtime
    ]


def compiled() -> list[str]:
    """Those of :data:`MODULES` loaded in this process from their extension."""
    suffixes = tuple(importlib.machinery.EXTENSION_SUFFIXES)
    return [
        m for m in MODULES if str(getattr(sys.modules.get(m), "__file__", "")).endswith(suffixes)
    ]


class _Sources(MetaPathFinder):
    """Finds each of :data:`MODULES` as its ``.py`` file, passing over the extension."""

    def find_spec(
        self, fullname: str, path: Sequence[str] | None, target: ModuleType | None = None
    ) -> ModuleSpec | None:
        if fullname not in MODULES:
            return None
        return importlib.util.spec_from_file_location(fullname, source(fullname))


def use_sources() -> None:
    """Import :data:`MODULES` from their source from now on (before any of them is loaded)."""
    if not any(isinstance(f, _Sources) for f in sys.meta_path):
        sys.meta_path.insert(0, _Sources())


def let_signals_in() -> None:
    """Nothing, run as Python: calling it lets pending signal handlers run (a time limit's
    timer, Ctrl-C), which compiled code never does by itself in a long loop."""


def guard() -> None:
    """At the package's import: the sources when asked for, or when an extension is stale."""
    if os.environ.get("AGENTBOX_PURE_PYTHON"):
        use_sources()
        return
    old = stale()
    if old:
        use_sources()
        sys.stderr.write(
            f"agentbox: the compiled {old[0]} is missing or older than its source; running the"
            " pure-Python"
            " modules (slower) until `make native` rebuilds them\n"
        )
