"""Running agents with an environment: synchronously, or decoupled from it (``--async``).

Synchronous (the default), one round at a time: the environment updates; then each agent in
turn (in the order they were declared) perceives, reads the messages delivered to it, runs one
reasoning cycle and acts — its actions are executed at once and their results reach it at its
next cycle; a message goes straight into its receiver's mailbox, so a receiver later in the
round reads it in that round (Jason's local architecture). The run ends when
every agent is idle and the environment has nothing more to happen, when an agent runs
``.stopMAS``, or after ``max_cycles`` rounds.

Sleeping agents cost nothing: an agent with nothing to do (``Agent.asleep``: no events,
running intentions, pending actions, messages or results, no intention waiting for a
condition) is not given a cycle until something arrives — a message (it runs in the round it
is delivered when its turn is still to come, as before), an action's result, a ``.wait``
deadline that has come, or, with an environment that has percepts, percepts that would change
its beliefs (the environment is still asked for every agent's percepts each round; the agent
runs when BUF would add or remove a belief). Such a cycle would change nothing, so the output
is the same and the agents that run keep their round-robin order; with many agents, the cost
of a round grows with the agents that have something to do, not with their number (as
Jason's agents sleep and are woken: TransitionSystem.canSleep, CentralisedAgArch).

Time: the runner keeps one clock for all the agents (in milliseconds). It is logical by
default: each round takes 1 ms, and when nothing is left to do in the whole system but
intentions waiting for a deadline (``.wait``, a question's timeout), it jumps to the earliest
deadline — so waits cost no rounds and wake in deadline order across agents. With
``realtime`` it is the wall time since the run started, and the runner sleeps until the next
deadline instead of jumping.

Asynchronous: the environment runs in its own thread at its own rate and publishes, each time,
a snapshot of every agent's percepts; agents take the latest snapshot at the start of each
cycle (all of one snapshot, never part of one) and queue their actions back to the
environment's thread, which executes them and returns the results after the snapshot that
follows them — the decoupling of the paper's SAVI ROS BDI node.

Either way, an environment may bring messages from outside the system (``messages()``, read
once a round, after ``update``: a model's user interface, ROS's inbox) and take those to agents
not in the system (``send_remote(message)``): agentbox.ros does, over ROS topics.

Both run the same reasoning cycle as the checker.
"""

from __future__ import annotations

import gc
import heapq
import sys
import threading
import time
from collections import defaultdict
from collections.abc import Callable, Iterable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any, TextIO

from agentbox.lang.ast import Struct, Term
from agentbox.lang.printer import format_term, print_trigger
from agentbox.runtime.agent import Agent
from agentbox.runtime.directory import Directory
from agentbox.runtime.environment import Environment, EnvironmentError, NoEnvironment
from agentbox.runtime.profile import Profile
from agentbox.runtime.trace import step_record
from agentbox.semantics.cycle import can_sleep
from agentbox.semantics.perception import perceives_change
from agentbox.semantics.state import Message
from agentbox.semantics.step import Step, Transition

__all__ = ["GC_FIRST_GENERATION", "RunOptions", "RunResult", "Runner", "roomy_gc"]


@dataclass
class RunOptions:
    """How to run: limits, output and tracing."""

    max_cycles: int | None = None
    seed: int | None = None
    realtime: bool = False
    log_actions: bool = False
    verbose: bool = False
    asynchronous: bool = False
    period: float = 0.01  # seconds between environment updates when asynchronous
    trace: list[dict[str, Any]] | None = None  # steps are appended here when given
    trace_minds: bool = True
    profile: Profile | None = None  # the reasoning profile, filled when given (--profile)


@dataclass
class RunResult:
    """How a run ended."""

    rounds: int
    reason: str  # "idle", "stopMAS", "max-cycles", "waiting", "environment-error"
    errors: int = 0  # intentions dropped on an unhandled failure
    messages: list[str] = field(default_factory=list)

    @property
    def failed(self) -> bool:
        return self.errors > 0 or self.reason == "environment-error"


Observer = Callable[[Agent, Transition], None]

#: the first generation of Python's cyclic garbage collector while agents run (CPython's
#: default is 700 objects)
GC_FIRST_GENERATION = 10_000


@contextmanager
def roomy_gc() -> Iterator[None]:
    """A larger first generation for the cyclic garbage collector while agents run, restored
    afterwards. The engine makes many small objects that live long (terms, intended means)
    and few reference cycles; with the default, each 700 new ones start a collection, which
    also walks the younger survivors — a deep intention's 100,000 frames made a quarter of the
    run collections that found nothing (the checker, whose states live on, suspends the
    collector instead: checker.monitor). Cycles are still collected, only less often."""
    old = gc.get_threshold()
    if 0 < old[0] < GC_FIRST_GENERATION:
        gc.set_threshold(GC_FIRST_GENERATION, *old[1:])
    try:
        yield
    finally:
        gc.set_threshold(*old)


class Runner:
    """Runs a set of agents with an environment."""

    def __init__(
        self,
        agents: Sequence[Agent],
        env: Environment | None = None,
        options: RunOptions | None = None,
        out: TextIO | None = None,
        err: TextIO | None = None,
    ) -> None:
        self.agents = list(agents)
        self.env: Any = env if env is not None else NoEnvironment()
        self.options = options or RunOptions()
        self.out = out if out is not None else sys.stdout
        self.err = err if err is not None else sys.stderr
        self.by_name = {a.name: a for a in self.agents}
        # the agents know each other: a .send to any other name fails (receiver_not_found)
        names = frozenset(self.by_name)  # one set, shared
        self.directory = Directory()
        for a in self.agents:
            a.set_agents(names)
            a.use_directory(self.directory)
        # messages delivered, to be read at the receiver's next cycle; sent this round
        self.inbox: dict[str, list[Message]] = defaultdict(list)
        self._outbox: dict[str, list[Message]] = defaultdict(list)
        self.feedback: dict[str, list[tuple[int, bool, str]]] = defaultdict(list)
        self.observers: list[Observer] = []
        self.errors = 0
        self._start = time.monotonic()
        self._steps = 0
        # the system's clock (ms): the time of the current round
        self.clock = max((a.clock for a in self.agents), default=0)
        self._tick = min((a.config.tick for a in self.agents), default=1)
        # synchronous runs: which agents have something to do (indices in self.agents)
        self._index = {a.name: i for i, a in enumerate(self.agents)}
        self._next: set[int] | None = None  # to visit next round (None: every agent)
        # an agent that ran last round cannot sleep (so the system is not quiet)
        self._restless = False
        self._awake: set[int] = set()  # agents not asleep after their last cycle
        self._todo: list[int] = []  # this round's visits still to come (a heap)
        self._current: int | None = None  # the agent whose cycle is running

    # ---- environment calls (user code: every exception is reported, not raised) -------------

    def _env(self, what: str, fn: Callable[..., Any], *args: Any) -> Any:
        try:
            return fn(*args)
        except EnvironmentError:
            raise  # already a one-line message
        except Exception as e:
            shown = ", ".join(format_term(a) if isinstance(a, Struct) else str(a) for a in args)
            raise EnvironmentError(
                f"the environment failed in {what}({shown}): {type(e).__name__}: {e}"
            ) from None

    def _percepts(self, agent: Agent) -> list[Struct] | None:
        env = self.env
        if not getattr(env, "perceivable", True):
            return None
        return self._checked_percepts(agent.name)

    def _checked_percepts(self, name: str) -> list[Struct]:
        """``name``'s percepts, refused with a one-line error unless each is a ground literal."""
        percepts = list(self._env("percepts", self.env.percepts, name))
        for p in percepts:
            if not isinstance(p, Struct) or not p.ground:
                shown = format_term(p) if isinstance(p, Term) else repr(p)
                raise EnvironmentError(
                    f"the environment gave {name} a percept that is not a ground literal: {shown}"
                )
        return percepts

    def _execute(self, agent: Agent, action: Struct) -> bool:
        return bool(self._env("execute", self.env.execute, agent.name, action))

    # ---- one agent's cycle -------------------------------------------------------------------

    def _cycle(self, agent: Agent, percepts: list[Struct] | None) -> Step:
        options = self.options
        name = agent.name
        messages = self.inbox.pop(name, ()) if self.inbox else ()
        feedback = self.feedback.pop(name, ()) if self.feedback else ()
        tracing = options.trace is not None
        before = set(agent.belief_base.percepts()) if tracing else None
        profile = options.profile
        if profile is None:  # the agent's clock is the round's (its cycle adds its tick)
            step = agent.advance(percepts, messages, feedback, jump_clock=False, at=self.clock)
        else:
            times = profile.times(name)
            step = agent.advance(
                percepts, messages, feedback, jump_clock=False, times=times, at=self.clock
            )
        if step.outputs:
            write = self.out.write
            for line in step.outputs:
                write(f"[{name}] {line}\n")
        if step.actions and options.log_actions:
            for a in step.actions:
                self.out.write(f"[{name}] ACTION: {format_term(a)}\n")
        if step.failures:
            for f in step.failures:
                if f.dropped:
                    self.errors += 1
                    where = f" ({f.location})" if f.location else ""
                    self.err.write(
                        f"[{name}] {f.message}{where}; no failure plan for {f.trigger}: intention dropped\n"
                    )
                elif f.context is not None:
                    self.err.write(
                        f"[{name}] {f.message} (plan {f.context} at {f.location}): not applicable to {f.trigger}\n"
                    )
        if step.sent:
            for m in step.sent:
                self._deliver(agent, m)
        if self.directory.outbox:  # the directory's news for its subscribers
            for m in self.directory.take():
                if m.receiver in self.by_name:
                    self._outbox[m.receiver].append(m)
        if options.verbose or self.observers or tracing:
            self._report(agent, step.transition(), list(feedback), list(messages), before)
        self._steps += 1
        return step

    def _report(
        self,
        agent: Agent,
        t: Transition,
        feedback: list[tuple[int, bool, str]],
        messages: list[Message],
        before: set[Struct] | None,
    ) -> None:
        if self.options.verbose:
            self._verbose(agent, t)
        for obs in self.observers:
            obs(agent, t)
        if self.options.trace is not None:
            state = agent.state
            now = set(state.beliefs.percepts())
            assert before is not None
            self.options.trace.append(
                step_record(
                    self._steps,
                    agent.name,
                    agent.cycles,
                    t,
                    state,
                    percepts_added=sorted(now - before, key=format_term),
                    percepts_removed=sorted(before - now, key=format_term),
                    feedback=[(str(aid), ok) for aid, ok, _ in feedback],
                    received=messages,
                    with_mind=self.options.trace_minds,
                )
            )

    def _verbose(self, agent: Agent, t: Transition) -> None:
        parts = [f"cycle {agent.cycles}"]
        if t.event is not None:
            parts.append(f"event {print_trigger(t.event.trigger)}")
        if t.plan is not None:
            parts.append(f"plan {t.plan.name} ({t.plan.location})")
        if t.intention is not None:
            parts.append(f"intention {t.intention}")
        if t.actions:
            parts.append("actions " + ", ".join(format_term(a) for a in t.actions))
        self.err.write(f"[{agent.name}] " + "; ".join(parts) + "\n")

    def _deliver(self, sender: Agent, m: Message) -> None:
        """Put a message straight into its receiver's mailbox, as Jason's local architecture
        does (LocalAgArch.sendMsg): a receiver whose cycle comes later in the round reads it in
        this round, the sender itself and the agents before it in the next."""
        if m.receiver == "*":
            for a in self.agents:
                if a.name != sender.name and self.by_name.get(a.name) is a:
                    self.inbox[a.name].append(
                        Message(m.sender, a.name, m.ilf, m.content, m.msg_id, m.in_reply_to)
                    )
                    self._wake(a.name)
            return
        if m.receiver not in self.by_name:  # .send checks first; an agent may not know them
            remote = getattr(self.env, "send_remote", None)
            if remote is not None:  # an environment that reaches other systems (ROS's outbox)
                self._env("send_remote", remote, m)
                return
            self.err.write(f"[{sender.name}] .send: there is no agent called {m.receiver}\n")
            return
        self.inbox[m.receiver].append(m)
        self._wake(m.receiver)

    def _receive(self, incoming: Callable[[], Iterable[Message]]) -> None:
        """Messages from outside the system (a model's user interface, ROS's inbox) into their
        receivers' mailboxes, read in this round; one to no agent here is reported."""
        for m in self._env("messages", incoming):
            if m.receiver not in self.by_name:
                self.err.write(
                    f"agentbox: a message from {m.sender} to {m.receiver}, who is not here\n"
                )
                continue
            self.inbox[m.receiver].append(m)
            self._wake(m.receiver)

    def _wake(self, name: str) -> None:
        """Something arrived for ``name``: it runs this round if its turn is still to come,
        else next round."""
        later = self._next
        if later is None:
            return
        j = self._index[name]
        current = self._current
        if current is not None and j > current:
            heapq.heappush(self._todo, j)
        else:
            later.add(j)

    def _post(self) -> None:
        """The end of a round: the directory's news reach their subscribers' mailboxes."""
        if self._outbox:
            for name, messages in self._outbox.items():
                self.inbox[name].extend(messages)
                self._wake(name)
            self._outbox.clear()

    # ---- time ----------------------------------------------------------------------------

    def _quiet(self) -> bool:
        """Nothing can happen in the system before some deadline: no events, running
        intentions, messages or action results anywhere."""
        if self._restless or self.inbox or self._outbox or any(self.feedback.values()):
            return False
        if self._next is not None:  # the others are asleep
            agents = self.agents
            return all(agents[i].can_sleep for i in self._next)
        return all(a.can_sleep for a in self.agents)

    def _next_deadline(self) -> int | None:
        """The earliest deadline of the agents' waiting intentions (None: there is none)."""
        deadlines = [d for a in self.agents for d in a.deadlines()]
        return min(deadlines) if deadlines else None

    def _wall(self) -> int:
        return int((time.monotonic() - self._start) * 1000)

    def _advance_clock(self, perceivable: bool) -> None:
        """The time of the round that starts: a tick later (logical clock), or the wall time;
        when the system is quiet, the earliest deadline — jumped to, or slept until."""
        if self.options.realtime:
            now = self._wall()
            if self._quiet():
                deadline = self._next_deadline()
                if deadline is not None and deadline > now:
                    pause = (deadline - now) / 1000
                    # an environment with percepts keeps updating meanwhile
                    time.sleep(min(pause, self.options.period) if perceivable else pause)
                    now = self._wall()
            self.clock = max(self.clock, now)
            return
        self.clock += self._tick
        if self._quiet():
            deadline = self._next_deadline()
            if deadline is not None and deadline > self.clock:
                self.clock = deadline

    # ---- agents joining and leaving (.create_agent, .kill_agent) ---------------------------

    def add_agent(self, agent: Agent) -> None:
        """A new agent joins the running system: it is known to the others and runs from this
        round on (after those already in it)."""
        self.agents.append(agent)
        self.by_name[agent.name] = agent
        self._index[agent.name] = len(self.agents) - 1
        agent.use_directory(self.directory)
        agent.clock = self.clock
        self._introduce()
        self._wake(agent.name)

    def remove_agent(self, name: str) -> bool:
        """The agent ``name`` leaves the system (False: there is none): it runs no more and
        messages to it are not delivered. (Its place in the round stays, empty, so the
        others keep their order.)"""
        agent = self.by_name.pop(name, None)
        if agent is None:
            return False
        self._index.pop(name, None)
        i = self.agents.index(agent)
        self.agents[i] = Agent.from_source("", name)  # an agent with nothing to do, ever
        self._introduce()
        return True

    def _introduce(self) -> None:
        names = frozenset(self.by_name)
        for a in self.agents:
            a.set_agents(names)

    # ---- synchronous -----------------------------------------------------------------------

    def run(self) -> RunResult:
        """Run to the end (synchronously, or asynchronously when the options say so)."""
        with roomy_gc():
            if self.options.asynchronous:
                return self._run_async()
            env = self.env
            reset = getattr(env, "reset", None)
            try:
                if reset is not None:
                    self._env("reset", reset, self.options.seed)
                self._start = time.monotonic()
                return self._run_sync()
            except EnvironmentError as e:
                return RunResult(0, "environment-error", self.errors, [str(e)])

    def _run_sync(self) -> RunResult:
        env = self.env
        update = getattr(env, "update", None)
        if getattr(type(env), "update", None) is Environment.update:
            update = None  # the default does nothing
        finished = getattr(env, "finished", None)
        perceivable = getattr(env, "perceivable", True)
        incoming = getattr(env, "messages", None)
        limit = self.options.max_cycles
        agents = self.agents
        everyone = list(range(len(agents)))
        realtime = self.options.realtime
        profile = self.options.profile
        tick = self._tick
        heappop = heapq.heappop
        self._next = set(everyone)  # at first, every agent runs
        alarms: list[tuple[int, int]] = []  # (deadline, index) of agents asleep until then
        spare: set[int] = set()  # two sets of awake agents, last round's and this one's, reused
        rounds = 0
        while True:
            if limit is not None and rounds >= limit:
                return RunResult(rounds, "max-cycles", self.errors)
            if update is not None:
                self._env("update", update)
            if incoming is not None:
                self._receive(incoming)
            if self._restless and not realtime:  # not quiet: the clock just ticks
                self.clock += tick
            else:
                self._advance_clock(perceivable)
            clock = self.clock
            while alarms and alarms[0][0] <= clock:
                self._next.add(heapq.heappop(alarms)[1])
            # with percepts, every agent perceives (and runs if they change its beliefs)
            following = self._next
            if perceivable:
                if len(everyone) != len(agents):  # agents were created
                    everyone = list(range(len(agents)))
                todo = self._todo = list(everyone)
            elif len(following) == 1:
                todo = self._todo = list(following)
            else:
                todo = self._todo = sorted(following)
            following.clear()  # (the same set, reused) next round's visits, from this round's
            awake = self._awake  # those not asleep after their last cycle
            self._awake = now_awake = spare
            stop = False
            busy = False
            restless = False
            last = -1
            while todo:
                i = heappop(todo)
                if i == last:  # woken twice
                    continue
                last = i
                agent = agents[i]
                if profile is not None:
                    t0 = time.perf_counter()
                    percepts = self._percepts(agent) if perceivable else None
                    profile.add(agent.name, 0, time.perf_counter() - t0)
                else:
                    percepts = self._percepts(agent) if perceivable else None
                if i not in awake and not self._due(agent, percepts):
                    if not perceivable:
                        self._sleep(i, alarms)
                    continue
                self._current = i
                step = self._cycle(agent, percepts)
                self._current = None
                if step.actions:
                    fb = self.feedback[agent.name]
                    t0 = time.perf_counter()
                    for a in step.actions:
                        ok = self._execute(agent, a)
                        fb.append(
                            (
                                agent.pending_action_id(a),
                                ok,
                                "" if ok else "the environment failed the action",
                            )
                        )
                    if profile is not None:
                        profile.add(agent.name, 2, time.perf_counter() - t0)
                stop = stop or step.stopped
                busy = busy or bool(step.events or step.running or step.mailbox)
                if step.events or step.running or not agent.asleep:  # (asleep: can sleep)
                    if not restless:  # (the agent's own step; no .wait: it cannot sleep)
                        restless = not step.waiting or not can_sleep(step)
                    now_awake.add(i)
                    following.add(i)
                elif agent.name in self.feedback or agent.name in self.inbox:
                    following.add(i)
                elif not perceivable:
                    self._sleep(i, alarms)
            awake.clear()
            spare = awake
            self._restless = restless
            if self._outbox:
                self._post()
            rounds += 1
            if stop:
                return RunResult(rounds, "stopMAS", self.errors)
            if busy or self.inbox or self.feedback:
                continue
            env_done = finished() if finished is not None else True
            if env_done and all(a.idle for a in agents):
                return RunResult(rounds, "idle", self.errors)
            if env_done and not perceivable and not any(a.runnable for a in agents):
                return RunResult(
                    rounds,
                    "waiting",
                    self.errors,
                    [
                        "every agent is waiting (.wait, .suspend or an answer) and nothing else can happen"
                    ],
                )

    def _due(self, agent: Agent, percepts: list[Struct] | None) -> bool:
        """Whether the agent is given a cycle this round: it is awake, or something arrived
        (a message, an action's result, the deadline of a ``.wait``, percepts that change its
        beliefs)."""
        name = agent.name
        if name in self.inbox or name in self.feedback or not agent.asleep:
            return True
        clock = self.clock
        for d in agent.deadlines():
            if d <= clock:
                return True
        return percepts is not None and perceives_change(agent.belief_base, percepts)

    def _sleep(self, i: int, alarms: list[tuple[int, int]]) -> None:
        """Agent ``i`` is asleep: it is visited again when a message comes or at its earliest
        ``.wait`` deadline."""
        deadlines = self.agents[i].deadlines()
        if deadlines:
            heapq.heappush(alarms, (min(deadlines), i))

    # ---- asynchronous ----------------------------------------------------------------------

    def _dormant(self, agent: Agent, percepts: tuple[Struct, ...] | None, seen: object) -> bool:
        """The asynchronous runner need not give ``agent`` a cycle: nothing arrived (message,
        result, ``.wait`` deadline, a new snapshot that changes its beliefs) and it has nothing
        to do but wait — for its actions' results, too (they come from the other thread)."""
        name = agent.name
        if not agent.dormant or name in self.inbox or self.feedback.get(name):
            return False
        clock = self.clock
        if any(d <= clock for d in agent.deadlines()):
            return False
        if percepts is None or percepts is seen:
            return True
        return not perceives_change(agent.belief_base, percepts)

    def _run_async(self) -> RunResult:
        env = self.env
        names = [a.name for a in self.agents]
        lock = threading.Lock()
        actions: list[tuple[str, int, Struct]] = []
        results: dict[str, list[tuple[int, bool, str]]] = defaultdict(list)
        snapshot: dict[str, tuple[Struct, ...] | None] = {}
        stop = threading.Event()
        news = threading.Event()  # a snapshot or results came: sleeping agents may wake
        failure: list[str] = []
        perceivable = getattr(env, "perceivable", True)
        incoming = getattr(env, "messages", None)

        def publish() -> None:
            new = {}
            for n in names:
                new[n] = tuple(self._checked_percepts(n)) if perceivable else None
            nonlocal snapshot
            snapshot = new  # one reference: readers see all of a snapshot or none of it

        def environment_thread() -> None:
            try:
                reset = getattr(env, "reset", None)
                if reset is not None:
                    reset(self.options.seed)
                publish()
                ready.set()
                update = getattr(env, "update", None)
                while not stop.is_set():
                    with lock:
                        todo = list(actions)
                        actions.clear()
                    done: list[tuple[str, tuple[int, bool, str]]] = []
                    for name, aid, action in todo:
                        ok = bool(self._env("execute", env.execute, name, action))
                        done.append(
                            (name, (aid, ok, "" if ok else "the environment failed the action"))
                        )
                    if update is not None:
                        update()
                    publish()
                    # results after the snapshot that follows them: a cycle that reads a
                    # result perceives the world after its action
                    if done:
                        with lock:
                            for name, result in done:
                                results[name].append(result)
                    news.set()
                    stop.wait(self.options.period)
            except EnvironmentError as e:
                failure.append(str(e))
                ready.set()
                stop.set()
            except Exception as e:
                failure.append(f"the environment failed: {type(e).__name__}: {e}")
                ready.set()
                stop.set()

        ready = threading.Event()
        thread = threading.Thread(target=environment_thread, name="environment", daemon=True)
        thread.start()
        ready.wait()
        self._start = time.monotonic()
        limit = self.options.max_cycles
        rounds = 0
        idle_since: float | None = None
        seen: dict[str, object] = {}  # the snapshot each agent last perceived or checked
        try:
            while not stop.is_set():
                if limit is not None and rounds >= limit:
                    return RunResult(rounds, "max-cycles", self.errors)
                news.clear()
                self._advance_clock(perceivable)
                if incoming is not None:
                    self._receive(incoming)
                ran = False
                for agent in self.agents:
                    name = agent.name
                    with lock:
                        fb = results.pop(name, None)
                    if fb:
                        self.feedback[name].extend(fb)
                    snap = snapshot
                    percepts = snap.get(name)
                    if self._dormant(agent, percepts, seen.get(name)):
                        seen[name] = percepts
                        continue  # a cycle now would change nothing
                    seen[name] = percepts
                    ran = True
                    t = self._cycle(agent, list(percepts) if percepts is not None else None)
                    if t.actions:
                        with lock:
                            for a in t.actions:
                                actions.append((agent.name, agent.pending_action_id(a), a))
                self._post()
                if ran:  # rounds count those in which some agent reasoned
                    rounds += 1
                if any(a.stopped for a in self.agents):
                    return RunResult(rounds, "stopMAS", self.errors)
                waiting_actions = any(a.acting for a in self.agents)
                if all(a.idle for a in self.agents) and not self.inbox and not waiting_actions:
                    finished = getattr(env, "finished", None)
                    if finished is None or finished():
                        return RunResult(rounds, "idle", self.errors)
                    idle_since = idle_since or time.monotonic()
                    news.wait(self.options.period / 2)
                else:
                    idle_since = None
                    if not ran:  # every agent sleeps: until the environment's next news
                        news.wait(self.options.period)
                    elif waiting_actions and not any(a.runnable for a in self.agents):
                        time.sleep(self.options.period / 4)
            return RunResult(rounds, "environment-error", self.errors, failure)
        finally:
            stop.set()
            thread.join(timeout=2)
