"""Loading a user's Python file (an environment, a model) as a module, by path."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path
from types import ModuleType

__all__ = ["PythonFileError", "load_python_file"]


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
