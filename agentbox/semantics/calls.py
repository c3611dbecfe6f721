"""How a plan body calls an internal action, and what an internal action may do.

An internal action gets a :class:`Call`: its arguments (instantiated), the substitution, the
belief base and a few operations on the agent (output text, suspend the intention, drop
intentions, send messages...). It returns True (go on with ``call.subst``), False (the action
fails: the goal fails with ``error(ia_failed)`` and an empty message; raising a
:class:`ReasoningError` is Jason's throwing a JasonException), or an iterator of substitutions (the first is
taken; none is a failure). Internal actions that only answer questions (``.member``) are
written once as query functions and serve in contexts, rules and bodies alike; an internal
action with effects used in a context or a rule gets a :func:`query_call`, without an
intention.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import TYPE_CHECKING, Any

from agentbox.lang.ast import Deed, Struct, Term
from agentbox.semantics.errors import INTERNAL_ACTION, ReasoningError
from agentbox.semantics.registry import NOT_IN_CONTEXT
from agentbox.semantics.state import IM, Intention, Waiting
from agentbox.semantics.terms import Subst, resolve, unify

if TYPE_CHECKING:
    from agentbox.semantics.beliefs import BeliefBase
    from agentbox.semantics.logic import Query
    from agentbox.semantics.step import Step

__all__ = ["BodyAction", "Call", "query_call"]

# An internal action with effects: True (go on), False/None (it failed) or answers.
BodyAction = Callable[["Call"], "bool | Iterator[Subst] | None"]

# the intention of a call from a context or a rule: there is none
_NO_INTENTION = Intention(-1, ())


class Call:
    """One call of an internal action from a plan body (or, with :func:`query_call`, from a
    context or a rule: then ``intention`` is empty and ``im`` and ``deed`` are None)."""

    __slots__ = ("args", "deed", "done", "im", "intention", "raw", "step", "subst", "suspended")

    def __init__(
        self,
        step: Step,
        intention: Intention,
        im: IM | None,
        deed: Deed | None,
        raw: tuple[Term, ...] = (),
        subst: Subst | None = None,
        args: tuple[Term, ...] | None = None,
    ) -> None:
        self.step = step
        self.intention = intention
        self.im = im
        self.deed = deed
        if deed is not None:
            term = deed.term
            raw = term.args if isinstance(term, Struct) else ()
        self.raw: tuple[Term, ...] = raw
        s: Subst = im.subst if im is not None else (subst if subst is not None else {})
        if args is None:  # (``args``: the caller instantiated ``raw`` under ``s`` already)
            q = step.query
            args = tuple([a if a.inert else resolve(a, s, q) for a in raw])
        self.args = args
        self.subst: Subst = s
        self.suspended: Waiting | None = None
        # set when the action took care of the current intention itself (dropped it, ...)
        self.done = False

    # ---- reading ---------------------------------------------------------------------------

    @property
    def query(self) -> Query:
        return self.step.query

    @property
    def beliefs(self) -> BeliefBase:
        return self.step.beliefs

    @property
    def name(self) -> str:
        """The agent's name."""
        return self.step.config.name

    @property
    def clock(self) -> int:
        return self.step.clock

    def value(self, t: Term) -> Term:
        """``t`` instantiated under the current substitution."""
        return resolve(t, self.subst, self.step.query)

    # ---- binding ---------------------------------------------------------------------------

    def unify(self, a: Term, b: Term) -> bool:
        """Unify ``a`` and ``b``, keeping the bindings on success."""
        s = unify(a, b, self.subst, self.step.query)
        if s is None:
            return False
        self.subst = s
        return True

    def bind(self, index: int, value: Term) -> bool:
        """Unify argument ``index`` (as written) with ``value``."""
        return self.unify(self.raw[index], value)

    # ---- effects ---------------------------------------------------------------------------

    def output(self, text: str) -> None:
        """Text for the agent's console (``[agent] text``)."""
        self.step.outputs += (text,)

    def set_beliefs(self, bb: BeliefBase) -> None:
        self.step.set_beliefs(bb)

    def suspend(self, reason: str, until: int = 0, key: Any = None) -> None:
        """Set the calling intention aside (past this action when ``reason`` is ``wait``)."""
        im = self.im
        if im is None:
            raise ReasoningError(
                INTERNAL_ACTION, "only an internal action in a plan body can suspend its intention"
            )
        self.suspended = Waiting(
            self.intention.replace_top(im.with_body(im.body, self.subst)), reason, until, key
        )

    def fail(self, kind: str, message: str) -> ReasoningError:
        return ReasoningError(kind, message)


def query_call(step: Step, action: BodyAction, lit: Struct, s: Subst) -> Iterator[Subst]:
    """The answers of the internal action with effects ``lit`` used in a context or a rule
    (Jason runs any internal action there): True gives ``s`` with the call's bindings, an
    iterator all its answers. Those that suspend or change the current intention
    (``registry.NOT_IN_CONTEXT``) are an error, as Jason rejects them in contexts."""
    name = lit.functor
    if name in NOT_IN_CONTEXT:
        raise ReasoningError(
            INTERNAL_ACTION,
            f"the internal action {name} cannot be used in a plan context or a rule",
        )
    call = Call(step, _NO_INTENTION, None, None, lit.args, s)
    result = action(call)
    if result is None or result is False:
        return iter(())
    if result is True:
        return iter((call.subst,))
    return result
