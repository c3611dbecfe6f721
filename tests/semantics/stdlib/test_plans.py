"""Plans at run time (``.add_plan``, ``.remove_plan``, ``.relevant_plans``, ``.plan_label``)
and ``.abolish``, against Jason's ``jason/stdlib`` classes and its ``PlanLibrary``.

As Jason's PlanLibrary.add, a labelled plan of the program has ``source(self)`` and
``url("file.asl")`` annotations, one added at run time its source (``self`` too); a plan term
shows no context ``true`` (Plan.setContext). Probe p10 pins both."""

from __future__ import annotations

from pathlib import Path

from agentbox.lang.ast import CodeTerm, Struct
from agentbox.lang.parser import parse_term
from agentbox.lang.printer import format_term
from tests.semantics.harness import Run, run
from tests.semantics.stdlib.helpers import body, failure, prints


def parse_literal(text: str) -> Struct:
    t = parse_term(text)
    assert type(t) is Struct
    return t


def plans(r: Run) -> list[str]:
    """The agent's plans at the end, as plan terms, without the test's own ``+!g`` plan."""
    shown = [format_term(CodeTerm(p.plan)) for p in r.final.plans.plans]
    return [p for p in shown if not p.startswith("{ +!g <-")]


class TestAddPlan:
    def test_adds_a_plan_term_at_the_end(self) -> None:
        r = body(".add_plan({+!h : true <- .print(new)}); !h", "+!h : false <- .print(old).")
        assert plans(r) == ["{ +!h : false <- .print(old) }", "{ +!h <- .print(new) }"]
        assert r.outputs == ["new"]  # the added plan is used at once

    def test_adds_a_plan_given_as_text(self) -> None:
        r = body('.add_plan("@p1 +b(X) : X > 1 <- .print(X)."); +b(2)')
        assert plans(r) == ["{ @p1[source(self)] +b(X) : X > 1 <- .print(X) }"]
        assert r.outputs == ["2"]

    def test_at_the_beginning_it_is_chosen_first(self) -> None:
        r = body(".add_plan({+!h <- .print(new)}, self, begin); !h", "+!h <- .print(old).")
        assert plans(r)[0] == "{ +!h <- .print(new) }"
        assert r.outputs == ["new"]

    def test_a_list_at_the_beginning_ends_up_in_reverse_order(self) -> None:
        # add_plan.java adds the members one by one, each at the beginning
        r = body(".add_plan([{@a +!h <- .print(a)}, {@b +!h <- .print(b)}], self, begin); !h")
        assert plans(r)[:2] == [
            "{ @b[source(self)] +!h <- .print(b) }",
            "{ @a[source(self)] +!h <- .print(a) }",
        ]
        assert r.outputs == ["b"]

    def test_a_list_at_the_end_keeps_its_order(self) -> None:
        r = body(".add_plan([{@a +!h <- .print(a)}, {@b +!h <- .print(b)}]); !h")
        assert plans(r) == [
            "{ @a[source(self)] +!h <- .print(a) }",
            "{ @b[source(self)] +!h <- .print(b) }",
        ]
        assert r.outputs == ["a"]

    def test_the_source_annotates_the_label(self) -> None:
        r = body(".add_plan({@k +!h <- .print(x)}, bob); .plan_label(P, k); .print(P)")
        assert plans(r) == ["{ @k[source(bob)] +!h <- .print(x) }"]
        assert r.outputs == ["{ @k[source(bob)] +!h <- .print(x) }"]

    def test_an_equal_plan_only_gets_another_source(self) -> None:
        # PlanLibrary.add: "If the PL already has a plan equals to p, only a new source is added"
        r = body(
            ".add_plan({@k +!h <- .print(x)}, bob); .add_plan({+!h <- .print(x)}, ann);"
            " .add_plan({@k +!h <- .print(x)}, bob)"
        )
        assert plans(r) == ["{ @k[source(ann),source(bob)] +!h <- .print(x) }"]

    def test_a_plan_of_the_program_is_from_self(self) -> None:
        r = body(".add_plan({+!h <- .print(x)}, bob)", "@k +!h <- .print(x).")
        assert plans(r) == ['{ @k[source(bob),source(self),url("test.asl")] +!h <- .print(x) }']
        r = body(".add_plan({+!h <- .print(x)})", "@k +!h <- .print(x).")
        assert plans(r) == ['{ @k[source(self),url("test.asl")] +!h <- .print(x) }']

    def test_a_label_already_used_by_another_plan_is_an_error(self) -> None:
        assert failure(".add_plan({@k +!h <- .print(z)})", "@k +!h <- true.") == (
            "internal_action",  # thrown: Jason's JasonException
            "There already is a plan with label k",
        )

    def test_wrong_arguments(self) -> None:
        assert failure(".add_plan(foo)") == (
            "wrong_arguments",
            "Wrong argument for internal action '.add_plan': The term 'foo' can not be used as a "
            "plan for .add_plan.",
        )
        kind, message = failure('.add_plan("+!h <- ")')
        assert kind == "internal_action" and message.startswith(".add_plan: ")
        kind, message = failure(".add_plan")
        assert kind == "wrong_arguments" and "From 1 to 3 arguments are expected" in message


class TestRemovePlan:
    def test_removes_the_plan_with_that_label(self) -> None:
        r = body(".remove_plan(a); !h", "@a +!h <- .print(a). @b +!h <- .print(b).")
        assert plans(r) == ['{ @b[source(self),url("test.asl")] +!h <- .print(b) }']
        assert r.outputs == ["b"]

    def test_a_list_of_labels_and_the_book_s_at_sign_text(self) -> None:
        r = body(
            '.remove_plan([a, "@b"])', "@a +!h <- .print(a). @b +!h <- .print(b). @c +!h <- true."
        )
        assert plans(r) == ['{ @c[source(self),url("test.asl")] +!h }']

    def test_an_unknown_label_changes_nothing(self) -> None:
        r = body(".remove_plan(zz); .print(ok)", "@a +!h <- true.")
        assert (plans(r), r.outputs) == (['{ @a[source(self),url("test.asl")] +!h }'], ["ok"])

    def test_only_the_given_source_is_removed(self) -> None:
        # remove_plan.java: .remove_plan(l1) removes l1[source(self)]; a plan from bob stays
        r = body(
            ".add_plan({@k +!h <- .print(k)}, bob); .remove_plan(k); !h;"
            " .remove_plan(k, bob); .print(gone); !h"
        )
        assert r.outputs == ["k", "gone"]
        assert plans(r) == []
        assert r.failures == ["no_relevant"]

    def test_a_plan_with_another_source_stays(self) -> None:
        r = body(".add_plan({+!h <- .print(x)}, bob); .remove_plan(k)", "@k +!h <- .print(x).")
        assert plans(r) == ['{ @k[source(bob),url("test.asl")] +!h <- .print(x) }']

    def test_a_term_that_is_no_label_is_an_error(self) -> None:
        assert failure(".remove_plan(3)") == (
            "internal_action",
            ".remove_plan: 3 is not a plan label",
        )


class TestRelevantPlans:
    program = "@a[atomic] +!h(X) <- .print(a).\n@b +!h(1) <- .print(b).\n+!i <- true.\n"

    def test_lists_the_plans_whose_trigger_unifies_and_their_labels(self) -> None:
        """Variables anonymous, as relevant_plans.java's makeVarsAnnon (``X`` as ``_0X``;
        updated for issue 21)."""
        assert prints(".relevant_plans({+!h(2)}, L, N); .print(L); .print(N)", self.program) == [
            '[{ @a[atomic,source(self),url("test.asl")] +!h(_0X) <- .print(a) }]',
            '[a[atomic,source(self),url("test.asl")]]',
        ]
        assert prints(".relevant_plans({+!h(_)}, _, N); .print(N)", self.program) == [
            '[a[atomic,source(self),url("test.asl")],b[source(self),url("test.asl")]]'
        ]

    def test_a_trigger_as_text(self) -> None:
        assert prints('.relevant_plans("+!i", L, N); .print(N)', self.program) == ["[p2]"]

    def test_no_relevant_plan_is_the_empty_list(self) -> None:
        assert prints(".relevant_plans({-!h(_)}, L); .print(L)", self.program) == ["[]"]

    def test_the_sources_are_kept(self) -> None:
        # relevant_plans.java (Jason 3.3): the sources stay ("moved to the kqmlPlans that
        # answer askHow")
        out = prints(".add_plan({@k +!j <- true}, bob); .relevant_plans({+!j}, L, N); .print(L, N)")
        assert out == ["[{ @k[source(bob)] +!j <- true }][k[source(bob)]]"]

    def test_the_removal_of_every_plan_of_a_goal(self) -> None:
        r = body(".relevant_plans({+!h(_)}, _, L); .remove_plan(L)", self.program)
        assert plans(r) == ["{ +!i }"]

    def test_a_first_argument_that_is_no_trigger_is_an_error(self) -> None:
        assert failure(".relevant_plans(foo, L)") == (
            "wrong_arguments",
            "Wrong argument for internal action '.relevant_plans': first argument 'foo' must "
            "follow the syntax of a trigger.",
        )


class TestPlanLabel:
    def test_gives_the_plan_term_of_a_label(self) -> None:
        out = prints(".plan_label(P, b); .print(P)", "@a +!h <- true.\n@b +!h : x <- .print(b).")
        assert out == ['{ @b[source(self),url("test.asl")] +!h : x <- .print(b) }']

    def test_fails_for_a_label_of_no_plan(self) -> None:
        r = body(".plan_label(P, zz); .print(P)")
        assert (r.outputs, r.failures) == ([], ["ia_failed"])
        r = body('.plan_label(P, "b"); .print(P)', "@b +!h <- true.")
        assert (r.outputs, r.failures) == ([], ["ia_failed"])  # a string is no label

    def test_a_removed_plan_put_back_at_the_beginning(self) -> None:
        r = body(
            ".plan_label(P, b); .remove_plan(b); !h; .add_plan(P, self, begin); !h",
            "@a +!h <- .print(a).\n@b +!h : true <- .print(b).",
        )
        assert r.outputs == ["a", "b"]
        assert plans(r)[0] == '{ @b[source(self),url("test.asl")] +!h <- .print(b) }'


class TestAbolish:
    def test_removes_every_matching_belief_with_an_event_each(self) -> None:
        r = body(
            ".abolish(b(_)); .print(ok)",
            "b(1). b(2)[source(bob)]. c(1).\n-b(X)[source(S)] <- .print(del, X, S).",
        )
        assert r.outputs == ["ok", "del1self", "del2bob"]
        assert not r.believes("b(1)") and not r.believes("b(2)[source(bob)]")
        assert r.believes("c(1)")

    def test_only_the_beliefs_that_unify(self) -> None:
        r = body(".abolish(b(1, _))", "b(1, a). b(1, b). b(2, a).")
        assert not r.believes("b(1,a)") and not r.believes("b(1,b)")
        assert r.believes("b(2,a)")

    def test_a_variable_pattern_stands_for_any_belief(self) -> None:
        # abolish.java: "remove any beliefs that have ag1 as source"
        r = body(".abolish(_[source(ag1)])", "b(1)[source(ag1)]. c[source(ag1)]. d(2).")
        assert not r.believes("b(1)[source(ag1)]") and not r.believes("c[source(ag1)]")
        assert r.believes("d(2)")


class TestAssert:
    """jason/stdlib/asserta.java, assertz.java: add a belief at the beginning / the end, with
    an external event; only ``.asserta`` adds ``source(self)`` (assertz.java adds the literal
    as it is)."""

    def test_at_the_beginning_and_at_the_end(self) -> None:
        out = prints(".asserta(i(1)); .assertz(i(3)); .findall(I, i(I), L); .print(L)", "i(2).")
        assert out == ["[1,2,3]"]

    def test_the_sources(self) -> None:
        r = body(".asserta(a(1)); .assertz(z(1))")
        assert r.believes("a(1)[source(self)]")
        assert r.final.beliefs.find(parse_literal("z(1)")) == parse_literal("z(1)")

    def test_each_is_an_event(self) -> None:
        r = body(".asserta(a(1)); .assertz(z(1))", "+a(X) <- .print(a, X).\n+z(X) <- .print(z, X).")
        assert r.outputs == ["a1", "z1"]


# ---- .list_plans (jason/stdlib/list_plans.java) ------------------------------------------

LISTED = "+!h(1) : true <- .print(x); .print(y).\n+!h(2).\n+b <- .print(b).\n"


def test_list_plans_prints_every_plan_one_per_line() -> None:
    assert prints(".list_plans", LISTED) == [
        "+!h(1) <- .print(x); .print(y).",
        "+!h(2).",
        "+b <- .print(b).",
        "+!g <- .list_plans.",
    ]


def test_list_plans_with_a_trigger_prints_the_plans_it_unifies_with() -> None:
    assert prints(".list_plans({+!h(2)})", LISTED) == ["+!h(2)."]
    assert prints(".list_plans({-!h(_)})", LISTED) == []


def test_list_plans_of_something_not_a_trigger_is_an_error() -> None:
    assert failure(".list_plans(foo)", LISTED)[0] == "wrong_arguments"


def test_a_trigger_text_that_does_not_parse_is_an_error_not_a_crash() -> None:
    assert failure('.list_plans("+!(")', LISTED)[0] == "wrong_arguments"
    assert failure('.relevant_plans("+!(", L)', LISTED)[0] == "wrong_arguments"
    assert failure('.remove_plan("@(")', LISTED)[0] == "internal_action"


# ---- .include (jason/stdlib/include.java) --------------------------------------------------


def test_include_loads_a_file_into_the_running_agent_in_a_namespace(tmp_path: Path) -> None:
    (tmp_path / "mod.asl").write_text("count(1).\n!hi.\n+!hi : count(N) <- .print(hi, N).\n")
    src = '!g.\n+!g <- .include("mod.asl", m); ?m::count(C); .print(C).\n'
    main = tmp_path / "main.asl"
    main.write_text(src)
    r = run(src, filename=str(main))
    # the module's goal !m::hi runs as a new intention, after the plan that included it
    assert sorted(r.outputs) == ["1", "hi1"]
    assert r.believes("m::count(1)[source(self)]")


def test_include_of_a_missing_or_broken_file_fails_the_plan(tmp_path: Path) -> None:
    (tmp_path / "bad.asl").write_text("+!x <- .\n")
    main = tmp_path / "main.asl"
    for call in ('.include("nope.asl")', '.include("bad.asl")', ".include(5)"):
        src = f"!g.\n+!g <- {call}.\n"
        main.write_text(src)
        r = run(src, filename=str(main))
        assert r.failures and r.failures[0] in ("internal_action", "wrong_arguments"), call
