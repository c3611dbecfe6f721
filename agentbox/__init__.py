"""agentbox: run and verify BDI robot agents written in AgentSpeak (the Jason dialect).

The Python API (:mod:`agentbox.api`)::

    from agentbox import body_action, check, internal_action, load_agent, parse, run

Its names are loaded on first use, so that importing one module of the package (the parser,
the checker) does not load them all.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from agentbox import native

native.guard()  # compiled modules only while they match their source

if TYPE_CHECKING:
    from agentbox.api import (
        Agent,
        body_action,
        check,
        function,
        internal_action,
        load_agent,
        parse,
        run,
    )

__version__ = "0.1.0"

__all__ = [
    "Agent",
    "__version__",
    "body_action",
    "check",
    "function",
    "internal_action",
    "load_agent",
    "parse",
    "run",
]


def __getattr__(name: str) -> Any:
    """The API's names, from :mod:`agentbox.api` when first asked for."""
    if name in __all__:
        return getattr(importlib.import_module("agentbox.api"), name)
    raise AttributeError(f"module 'agentbox' has no attribute {name!r}")
