"""The directory facilitator of a multi-agent run: which agent provides which service (Jason's
``.df_register``, ``.df_deregister``, ``.df_search``, ``.df_subscribe``).

It belongs to the runner, as Jason's belongs to its infrastructure: the agents reach it through
their reasoning step (``Step.services``), and the runner delivers the ``provider(Agent,
Service)`` messages it sends to subscribers with the round's other messages. A service is its
text (``initiator`` and ``"initiator"`` are the same service), as in Jason's directory, and the
``provider`` messages name it as a string; searches answer in name order.
"""

from __future__ import annotations

from typing import Any

from agentbox.lang.ast import String, Struct, atom
from agentbox.semantics.state import Message

__all__ = ["Directory"]


class Directory:
    """Services by provider, subscriptions, and the messages for subscribers not yet sent."""

    def __init__(self) -> None:
        self.services: dict[str, list[str]] = {}
        self.subscribers: list[tuple[str, str]] = []
        self.outbox: list[Message] = []
        self._sent = 0
        # what creates and kills agents (.create_agent, .kill_agent): the runner's, if any
        self.platform: Any = None

    def register(self, agent: str, service: str) -> None:
        offered = self.services.setdefault(agent, [])
        if service in offered:
            return
        offered.append(service)
        for who, wanted in self.subscribers:
            if wanted == service:
                self._tell(who, agent, service)

    def deregister(self, agent: str, service: str) -> None:
        offered = self.services.get(agent)
        if offered is not None and service in offered:
            offered.remove(service)

    def search(self, service: str) -> list[str]:
        return sorted(a for a, offered in self.services.items() if service in offered)

    def subscribe(self, agent: str, service: str) -> None:
        for provider in self.search(service):
            self._tell(agent, provider, service)
        self.subscribers.append((agent, service))

    def take(self) -> list[Message]:
        """The messages to subscribers since the last call."""
        out, self.outbox = self.outbox, []
        return out

    def _tell(self, receiver: str, provider: str, service: str) -> None:
        self._sent += 1
        content = Struct("provider", (atom(provider), String(service)))
        self.outbox.append(Message("df", receiver, "tell", content, f"df{self._sent}"))
