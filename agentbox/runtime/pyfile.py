"""Loading a user's Python file (an environment, a model, a project's internal actions) as a
module, by path."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path
from types import ModuleType

__all__ = ["ACTIONS_FILE", "PythonFileError", "load_actions", "load_python_file"]


class PythonFileError(Exception):
    """The file could not be loaded; the message says why, in one line."""


def load_python_file(path: Path, module_name: str) -> ModuleType:
    """The module the file ``path`` defines, registered as ``module_name`` (so that its
    classes pickle and its dataclasses resolve their annotations)."""
    spec = importlib.util.spec_from_file_location(module_name, path)
    if spec is None or spec.loader is None:
        raise PythonFileError(f"{path}: cannot be loaded")
    module = importlib.util.module_from_spec(spec)
    sys.modules[module_name] = module
    try:
        spec.loader.exec_module(module)
    except Exception as e:
        del sys.modules[module_name]
        raise PythonFileError(f"{type(e).__name__}: {e}") from None
    return module


ACTIONS_FILE = "actions.py"


def load_actions(folder: Path) -> ModuleType | None:
    """Import a project's own internal actions: the file ``actions.py`` in ``folder``, if there
    is one, whose ``@internal_action`` / ``@body_action`` decorators register them for the
    agents loaded afterwards (None: there is no such file)."""
    source = folder / ACTIONS_FILE
    if not source.is_file():
        return None
    tag = "".join(c if c.isalnum() else "_" for c in folder.resolve().name)
    return load_python_file(source, f"agentbox_actions_{tag}")
