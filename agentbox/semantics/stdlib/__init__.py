"""Jason's standard library of internal actions and functions, by family.

Importing this package registers everything in :mod:`agentbox.semantics.registry`
(:mod:`agentbox.semantics.loader` does, before it loads an agent).
"""

from agentbox.semantics.stdlib import arith as _arith  # noqa: F401
from agentbox.semantics.stdlib import collections as _collections  # noqa: F401
from agentbox.semantics.stdlib import comm as _comm  # noqa: F401
from agentbox.semantics.stdlib import directory as _directory  # noqa: F401
from agentbox.semantics.stdlib import intentions as _intentions  # noqa: F401
from agentbox.semantics.stdlib import io as _io  # noqa: F401
from agentbox.semantics.stdlib import kqml as _kqml  # noqa: F401
from agentbox.semantics.stdlib import lists as _lists  # noqa: F401
from agentbox.semantics.stdlib import namespaces as _namespaces  # noqa: F401
from agentbox.semantics.stdlib import plans as _plans  # noqa: F401
from agentbox.semantics.stdlib import platform as _platform  # noqa: F401
from agentbox.semantics.stdlib import queries as _queries  # noqa: F401
from agentbox.semantics.stdlib import search as _search  # noqa: F401
from agentbox.semantics.stdlib import strings as _strings  # noqa: F401
from agentbox.semantics.stdlib import terms as _terms  # noqa: F401

__all__: list[str] = []
