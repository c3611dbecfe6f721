"""agentbox: run and verify BDI robot agents written in AgentSpeak (the Jason dialect)."""

__version__ = "0.1.0"
