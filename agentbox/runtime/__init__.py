"""Running agents: environments, the synchronous and asynchronous runners, projects."""

from agentbox.runtime.agent import Agent
from agentbox.runtime.environment import AcceptEnvironment, Environment, NoEnvironment, percept
from agentbox.runtime.runner import Runner, RunOptions, RunResult

__all__ = [
    "AcceptEnvironment",
    "Agent",
    "Environment",
    "NoEnvironment",
    "RunOptions",
    "RunResult",
    "Runner",
    "percept",
]
