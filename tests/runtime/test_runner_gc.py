"""The runner's garbage-collector setting (issue 13, speed): while agents run, the cyclic
collector's first generation is larger (fewer collections walking long-lived terms and
intended means), and the caller's setting is back afterwards. (Jason runs on the JVM, whose
collector needs no such setting; this changes no outcome, only when cycles are collected.)"""

from __future__ import annotations

import gc
import io

from agentbox.runtime import Agent
from agentbox.runtime.runner import GC_FIRST_GENERATION, Runner, roomy_gc
from agentbox.semantics.step import Transition


def test_a_run_has_a_roomy_first_generation_and_restores_it() -> None:
    before = gc.get_threshold()
    seen: list[int] = []
    runner = Runner([Agent.from_source("!g(3).\n+!g(N) : N > 0 <- !g(N - 1).\n+!g(0).\n")])
    runner.out = io.StringIO()

    def observe(agent: Agent, t: Transition) -> None:
        seen.append(gc.get_threshold()[0])

    runner.observers.append(observe)
    assert runner.run().reason == "idle"
    assert seen and all(n == max(GC_FIRST_GENERATION, before[0]) for n in seen)
    assert gc.get_threshold() == before


def test_a_larger_or_disabled_setting_is_kept() -> None:
    before = gc.get_threshold()
    try:
        gc.set_threshold(0, *before[1:])  # collection off by threshold: left off
        with roomy_gc():
            assert gc.get_threshold()[0] == 0
        gc.set_threshold(GC_FIRST_GENERATION * 2, *before[1:])
        with roomy_gc():
            assert gc.get_threshold()[0] == GC_FIRST_GENERATION * 2
    finally:
        gc.set_threshold(*before)
