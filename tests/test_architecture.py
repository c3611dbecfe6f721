"""The layering of the code base, read from its imports with ``ast``.

Three rules, checked over every module of ``agentbox`` and ``checker`` (function-local imports
included, relative imports resolved, ``from pkg import name`` counted as importing the submodule
``pkg.name`` when there is one):

- no import circle: the module graph has no strongly connected component of more than one module;
- no module imports another module's underscore names (``from x import _y``, or ``x._y`` on a
  module imported as ``x``);
- ``checker`` is a generic model checker: it never imports ``agentbox``.

Imports under ``if TYPE_CHECKING:`` name types for annotations and never run; they may point
up the layers (a low module annotating with a higher module's class) and are left out of the
graph. Every other import, module-level or function-local, must point down.
"""

from __future__ import annotations

import ast
from collections.abc import Iterator
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import networkx as nx

ROOT = Path(__file__).resolve().parent.parent
PACKAGES = ("agentbox", "checker")
KERNEL = "agentbox.semantics"


@dataclass(frozen=True)
class Import:
    """One import of ``target`` by ``source`` (``name``: the name taken from it, if any)."""

    source: str
    target: str
    name: str | None
    line: int
    typing_only: bool = False  # under ``if TYPE_CHECKING:``: names for annotations, never run


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


@cache
def modules() -> dict[str, Path]:
    """Every module of the project's packages, by dotted name."""
    out: dict[str, Path] = {}
    for package in PACKAGES:
        for path in sorted((ROOT / package).rglob("*.py")):
            out[_module_name(path)] = path
    return out


def _resolve(source: str, level: int, module: str | None) -> str:
    """The absolute name of a (possibly relative) ``from`` import in ``source``."""
    if level == 0:
        return module or ""
    is_package = modules()[source].name == "__init__.py"
    base = source.split(".")
    drop = level - 1 if is_package else level
    base = base[: len(base) - drop] if drop else base
    return ".".join([*base, module] if module else base)


def _tree(source: str, text: str | None = None) -> ast.Module:
    return ast.parse(modules()[source].read_text(encoding="utf-8") if text is None else text)


def _imports_of(source: str, text: str | None = None) -> Iterator[Import]:
    """The imports of project modules in ``source`` (its file, or ``text`` as if it were)."""
    known = modules()
    tree = _tree(source, text)
    typing_only = _typing_only_lines(tree)
    for node in ast.walk(tree):
        only = node.lineno in typing_only if isinstance(node, ast.stmt) else False
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.split(".")[0] in PACKAGES:
                    yield Import(source, alias.name, None, node.lineno, only)
        elif isinstance(node, ast.ImportFrom):
            target = _resolve(source, node.level, node.module)
            if target.split(".")[0] not in PACKAGES:
                continue
            for alias in node.names:
                sub = f"{target}.{alias.name}"
                if sub in known:
                    yield Import(source, sub, None, node.lineno, only)
                else:
                    yield Import(source, target, alias.name, node.lineno, only)


def _typing_only_lines(tree: ast.Module) -> set[int]:
    """The lines of the statements inside ``if TYPE_CHECKING:`` blocks."""
    lines: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and (
            (isinstance(node.test, ast.Name) and node.test.id == "TYPE_CHECKING")
            or (isinstance(node.test, ast.Attribute) and node.test.attr == "TYPE_CHECKING")
        ):
            for inner in node.body:
                for sub in ast.walk(inner):
                    if isinstance(sub, ast.stmt):
                        lines.add(sub.lineno)
    return lines


def _private_attributes(source: str, text: str | None = None) -> Iterator[Import]:
    """``x._y`` where ``x`` is bound by ``import pkg.x as x`` or ``from pkg import x``."""
    known = modules()
    tree = _tree(source, text)
    bound: dict[str, str] = {}
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name in known:
                    bound[alias.asname or alias.name] = alias.name
        elif isinstance(node, ast.ImportFrom):
            target = _resolve(source, node.level, node.module)
            for alias in node.names:
                if f"{target}.{alias.name}" in known:
                    bound[alias.asname or alias.name] = f"{target}.{alias.name}"
    for node in ast.walk(tree):
        if (
            isinstance(node, ast.Attribute)
            and isinstance(node.value, ast.Name)
            and node.value.id in bound
            and node.attr.startswith("_")
            and not node.attr.startswith("__")
        ):
            yield Import(source, bound[node.value.id], node.attr, node.lineno)


@cache
def imports() -> tuple[Import, ...]:
    """Every import inside the project, from every module."""
    out: list[Import] = []
    for source in modules():
        out += [i for i in _imports_of(source) if i.target in modules()]
    return tuple(out)


def graph() -> nx.DiGraph:
    """The modules and the imports that run (those for annotations only are left out: a
    module may name a higher module's types under ``TYPE_CHECKING``, never use them)."""
    g = nx.DiGraph()
    g.add_nodes_from(modules())
    for i in imports():
        if i.source != i.target and not i.typing_only:
            g.add_edge(i.source, i.target, line=i.line)
    return g


def _short(module: str) -> str:
    prefix = KERNEL + "."
    return module[len(prefix) :] if module.startswith(prefix) else module


def circles() -> list[tuple[str, ...]]:
    """The strongly connected components of more than one module, each sorted (short names)."""
    found = [c for c in nx.strongly_connected_components(graph()) if len(c) > 1]
    return sorted(tuple(sorted(_short(m) for m in c)) for c in found)


def private_imports() -> list[Import]:
    """Imports of another module's single-underscore names (dunders are public protocol)."""
    out = [
        i
        for i in imports()
        if i.name is not None
        and i.name.startswith("_")
        and not i.name.startswith("__")
        and i.source != i.target
    ]
    for source in modules():
        out += [i for i in _private_attributes(source) if i.source != i.target]
    return out


def _in_kernel(module: str) -> bool:
    return module == KERNEL or module.startswith(KERNEL + ".")


def _describe_circle(members: tuple[str, ...]) -> str:
    """A circle as its modules with the edges that close it (module:line -> module)."""
    full = {m if m.startswith(PACKAGES) else f"{KERNEL}.{m}" for m in members}
    g = graph().subgraph(full)
    edges = [f"    {_short(a)}:{g.edges[a, b]['line']} -> {_short(b)}" for a, b in sorted(g.edges)]
    return "  (" + ", ".join(members) + ")\n" + "\n".join(edges)


def test_no_import_circles() -> None:
    found = circles()
    assert not found, (
        "import circles (strongly connected modules, with their edges):\n"
        + "\n".join(_describe_circle(c) for c in found)
    )


def test_no_private_imports() -> None:
    found = private_imports()
    assert not found, "imports of another module's underscore names:\n" + "\n".join(
        f"  {i.source}:{i.line} takes {i.name} from {i.target}" for i in found
    )


def test_checker_does_not_import_agentbox() -> None:
    bad = [
        i
        for i in imports()
        if (i.source == "checker" or i.source.startswith("checker."))
        and i.target.split(".")[0] == "agentbox"
    ]
    assert not bad, "checker is generic; it imports agentbox in:\n" + "\n".join(
        f"  {i.source}:{i.line} -> {i.target}" for i in bad
    )


def test_the_reader_sees_local_relative_and_submodule_imports() -> None:
    """The reader counts function-local imports, resolves relative ones, takes ``from pkg
    import name`` for the submodule ``pkg.name`` when there is one, and sees private names."""
    text = (
        "import agentbox.lang.ast\n"
        "from agentbox.semantics import rules\n"
        "def f():\n"
        "    from . import lists\n"
        "    from ..terms import unify\n"
        "    from agentbox.semantics.rules import _advance\n"
        "    return rules._continue\n"
    )
    source = "agentbox.semantics.stdlib.io"
    got = {(i.target, i.name) for i in _imports_of(source, text)}
    assert got == {
        ("agentbox.lang.ast", None),
        ("agentbox.semantics.rules", None),
        ("agentbox.semantics.stdlib.lists", None),
        ("agentbox.semantics.terms", "unify"),
        ("agentbox.semantics.rules", "_advance"),
    }
    private = {(i.target, i.name) for i in _private_attributes(source, text)}
    assert private == {("agentbox.semantics.rules", "_continue")}
    assert _resolve("agentbox.semantics.stdlib", 1, "lists") == "agentbox.semantics.stdlib.lists"


def test_imports_for_annotations_only_are_marked() -> None:
    """An import under ``if TYPE_CHECKING:`` is typing-only (left out of the graph); one
    beside it is not."""
    text = (
        "from typing import TYPE_CHECKING\n"
        "from agentbox.semantics import terms\n"
        "if TYPE_CHECKING:\n"
        "    from agentbox.semantics.step import Step\n"
    )
    got = {(i.target, i.typing_only) for i in _imports_of("agentbox.semantics.logic", text)}
    assert got == {("agentbox.semantics.terms", False), ("agentbox.semantics.step", True)}


def test_the_semantics_imports_at_module_level_only() -> None:
    """An import inside a function hides a dependency (and, usually, a circle): the semantics
    has none, so its layering is all in the graph above."""
    local = []
    for source, path in modules().items():
        if not _in_kernel(source):
            continue
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                local += [
                    f"  {source}:{sub.lineno}"
                    for sub in ast.walk(node)
                    if isinstance(sub, ast.Import | ast.ImportFrom)
                ]
    assert not local, "imports inside functions:\n" + "\n".join(local)
