"""The layering of the code base, read from its imports with ``ast``.

Three rules, checked over every module of ``agentbox`` and ``checker`` (function-local imports
included, relative imports resolved, ``from pkg import name`` counted as importing the submodule
``pkg.name`` when there is one):

- no import circle: the module graph has no strongly connected component of more than one module;
- no module imports another module's underscore names (``from x import _y``, or ``x._y`` on a
  module imported as ``x``);
- ``checker`` is a generic model checker: it never imports ``agentbox``.

``KNOWN_CIRCLES`` and ``KNOWN_PRIVATE_IMPORTS`` list what the semantics kernel still does (issue 11:
``rules.py`` holds both the book's rules and the intention kernel the rest of the semantics
needs). They may only name modules inside ``agentbox.semantics``, and every entry must still occur:
when a fix removes one, the test says so and the entry goes, so the lists only shrink.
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

# The import circles inside the semantics kernel (issue 11), each the sorted tuple of its modules
# (names relative to agentbox.semantics). A circle found must lie inside one of these; when the
# kernel is untangled the entry is shrunk or removed (the last test insists).
KNOWN_CIRCLES: tuple[tuple[str, ...], ...] = (
    (
        "calls",
        "compile",
        "fork",
        "logic",
        "messages",
        "program",
        "rules",
        "selection",
        "state",
        "step",
    ),
    ("code", "terms"),
)

# The underscore names that kernel modules take from rules.py, which holds both the book's rules
# and the intention operations below them (issue 11): (importing module, imported module, name),
# names relative to agentbox.semantics.
KNOWN_PRIVATE_IMPORTS: tuple[tuple[str, str, str], ...] = (
    ("calls", "rules", "_advance"),
    ("calls", "rules", "_continue"),
    ("cycle", "rules", "_requeue"),
    ("cycle", "rules", "_wake"),
    ("messages", "rules", "_advance"),
    ("messages", "rules", "_continue"),
    ("stdlib.intentions", "rules", "_advance"),
)


@dataclass(frozen=True)
class Import:
    """One import of ``target`` by ``source`` (``name``: the name taken from it, if any)."""

    source: str
    target: str
    name: str | None
    line: int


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
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.split(".")[0] in PACKAGES:
                    yield Import(source, alias.name, None, node.lineno)
        elif isinstance(node, ast.ImportFrom):
            target = _resolve(source, node.level, node.module)
            if target.split(".")[0] not in PACKAGES:
                continue
            for alias in node.names:
                sub = f"{target}.{alias.name}"
                if sub in known:
                    yield Import(source, sub, None, node.lineno)
                else:
                    yield Import(source, target, alias.name, node.lineno)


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
    g = nx.DiGraph()
    g.add_nodes_from(modules())
    for i in imports():
        if i.source != i.target:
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
    new = [c for c in found if not any(set(c) <= set(k) for k in KNOWN_CIRCLES)]
    assert not new, "import circles (strongly connected modules, with their edges):\n" + "\n".join(
        _describe_circle(c) for c in new
    )


def test_no_private_imports() -> None:
    known = set(KNOWN_PRIVATE_IMPORTS)
    new = [
        i
        for i in private_imports()
        if (_short(i.source), _short(i.target), i.name) not in known
        or not (_in_kernel(i.source) and _in_kernel(i.target))
    ]
    assert not new, "imports of another module's underscore names:\n" + "\n".join(
        f"  {i.source}:{i.line} takes {i.name} from {i.target}" for i in new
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


def test_allow_lists_only_name_the_kernel_and_still_occur() -> None:
    """The allow-lists shrink as the kernel is untangled: an entry that no longer occurs goes."""
    kernel = {_short(m) for m in modules() if _in_kernel(m)}
    for members in KNOWN_CIRCLES:
        assert set(members) <= kernel, f"{members}: only modules of {KERNEL} may be allowed"
        assert members == tuple(sorted(members)), f"sort the entry {members}"
    for source, target, _name in KNOWN_PRIVATE_IMPORTS:
        assert {source, target} <= kernel, f"{source}, {target}: only {KERNEL} may be allowed"
    found = set(circles())
    gone = [c for c in KNOWN_CIRCLES if c not in found]
    assert not gone, f"these circles are gone (or changed): remove them from KNOWN_CIRCLES: {gone}"
    taken = {(_short(i.source), _short(i.target), i.name) for i in private_imports()}
    gone_private = [p for p in KNOWN_PRIVATE_IMPORTS if p not in taken]
    assert not gone_private, (
        f"these private imports are gone: remove them from KNOWN_PRIVATE_IMPORTS: {gone_private}"
    )


def test_the_reader_sees_local_relative_and_submodule_imports() -> None:
    """The reader counts function-local imports, resolves relative ones, takes ``from pkg
    import name`` for the submodule ``pkg.name`` when there is one, and sees private names."""
    text = (
        "import agentbox.lang.ast\n"
        "from agentbox.semantics import rules\n"
        "def f():\n"
        "    from . import registry\n"
        "    from ..terms import unify\n"
        "    from agentbox.semantics.rules import _advance\n"
        "    return rules._continue\n"
    )
    source = "agentbox.semantics.stdlib.io"
    got = {(i.target, i.name) for i in _imports_of(source, text)}
    assert got == {
        ("agentbox.lang.ast", None),
        ("agentbox.semantics.rules", None),
        ("agentbox.semantics.stdlib.registry", None),
        ("agentbox.semantics.terms", "unify"),
        ("agentbox.semantics.rules", "_advance"),
    }
    private = {(i.target, i.name) for i in _private_attributes(source, text)}
    assert private == {("agentbox.semantics.rules", "_continue")}
    assert _resolve("agentbox.semantics.stdlib", 1, "registry") == (
        "agentbox.semantics.stdlib.registry"
    )
