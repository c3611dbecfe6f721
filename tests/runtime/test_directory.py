"""The directory facilitator of a multi-agent run (Jason's .df_register, .df_deregister,
.df_search, .df_subscribe; its local directory: jason/infra/local/BaseLocalMAS.java)."""

from __future__ import annotations

import io

from agentbox.runtime import Agent, Runner, RunOptions
from tests.semantics.stdlib.helpers import failure


def run(*agents: tuple[str, str]) -> list[str]:
    out = io.StringIO()
    ags = [Agent.from_source(src, name) for name, src in agents]
    Runner(ags, None, RunOptions(max_cycles=100), out, io.StringIO()).run()
    return out.getvalue().splitlines()


def test_search_finds_the_providers_of_a_service_in_name_order() -> None:
    out = run(
        ("zed", '!r. +!r <- .df_register("seller").'),
        ("amy", "!r. +!r <- .df_register(seller)."),
        ("bob", "!r. +!r <- .df_register(buyer)."),
        ("c", '!s. +!s <- .wait(10); .df_search(seller, L); .df_search("buyer", B); .print(L, B).'),
    )
    # a service is its text: seller and "seller" are the same service
    assert out == ["[c] [amy,zed][bob]"]


def test_deregistered_agents_are_not_found() -> None:
    out = run(
        ("a", "!r. +!r <- .df_register(s); .df_deregister(s)."),
        ("b", "!r. +!r <- .df_register(s, t)."),
        ("c", "!s. +!s <- .wait(10); .df_search(s, L); .df_search(s, t, T); .print(L, T)."),
    )
    assert out == ["[c] [][b]"]


def test_subscribers_are_told_of_providers_now_and_to_come() -> None:
    out = run(
        ("early", "!r. +!r <- .df_register(s)."),
        (
            "sub",
            '!w. +!w <- .wait(5); .df_subscribe(s). +provider(A, S)[source(df)] <- .print(A, " ", S).',
        ),
        ("late", "!r. +!r <- .wait(20); .df_register(s)."),
    )
    assert out == ["[sub] early s", "[sub] late s"]


def test_without_a_multi_agent_run_there_is_no_directory() -> None:
    kind, message = failure(".df_search(s, L)")
    assert kind == "internal_action" and "no directory facilitator" in message  # thrown
