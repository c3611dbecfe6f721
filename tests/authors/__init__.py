"""The paper authors' own programs, run on agentbox (their sources are never in this repository)."""
