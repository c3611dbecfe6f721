"""Verifying agents: an agent and its environment model explored by :mod:`checker`.

This package is the only bridge between AgentSpeak and the checker: it makes an agent with a
model's checking face into a transition system (:mod:`.system`), gives properties their atoms
(:mod:`.atoms`) and patterns (:mod:`.properties`), and turns counterexamples back into
AgentSpeak terms (:mod:`.explain`).
"""
