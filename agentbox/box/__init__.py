"""The Agent in a Box behaviour library, written in AgentSpeak (the ``.asl`` files here).

Agents include it by name, ``{ include("box/box.asl") }``; see ``docs/box.md``.
"""
