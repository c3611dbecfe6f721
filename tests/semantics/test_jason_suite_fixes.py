"""What Jason's own test suite (``tools/jason_suite.py``, issue 21) showed agentbox did not do as
Jason 3.3 does, each checked here on a small agent of our own. The expected outputs are what
Jason 3.3 printed for the same programs (its ``RunLocalMAS``, one agent per program).
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from agentbox.lang.ast import Struct, Var, atom
from agentbox.lang.parser import parse_program
from agentbox.semantics.beliefs import BeliefBase
from agentbox.semantics.loader import load_agent
from agentbox.semantics.stdlib.arith import java_next, java_seed, next_double, next_int
from tests.semantics.harness import run
from tests.semantics.stdlib.helpers import FakeStep, prints

ROOT = Path(__file__).resolve().parents[2]

# ---- .intention: the rest of the body as written, its variables fresh ------------------------


class TestIntentionBody:
    """``IntendedMeans.getAsTerm``: the body is the plan's code without the intention's bindings,
    its variables renamed to fresh anonymous ones (``makeVarsAnnon``); the map names each
    variable with a fresh anonymous variable (``Unifier.getAsTerm``)."""

    def test_the_body_has_no_bindings_and_fresh_variables(self) -> None:
        r = run(
            "!g.\n+!g <- X = 5; !h(X, Y); .print(done).\n"
            "+!h(A, B) : .intention(_, _, [im(_, _, {Test; _}, M)|_], current)\n"
            "  <- .print(Test); .print(M).\n"
        )
        assert r.outputs == ["!h(_2X,_3Y)", "[map(_1X,5)]", "done"]

    def test_two_answers_never_share_a_variable(self) -> None:
        out = prints(
            ".intention(_, _, [im(_, _, B1, _)], current); "
            ".intention(_, _, [im(_, _, B2, _)], current); "
            "if (B1 == B2) { .print(same) } else { .print(distinct) }; X = 1"
        )
        assert out == ["distinct"]

    def test_a_function_in_the_stack_is_not_called_again(self) -> None:
        # the trigger and the map are cloned, not evaluated: reading the stack draws nothing
        # (binding P evaluates the plan term once, in Jason too)
        out = prints(
            ".set_random_seed(20); P = { +!x <- Y = math.random(10) }; !h(P); .random(R); "
            ".print(R); .set_random_seed(20); !h(P); .random(R2); .print(R2)",
            "+!h(P) : .intention(_, _, S, current) <- true.",
        )
        assert out == ["0.20600366582289698", "0.7320427537419555"]


# ---- beliefs with variables --------------------------------------------------------------------


class TestBeliefsWithVariables:
    """``TransitionSystem.prepareBodyForEvent``: ``+b`` renames the belief's variables apart, so
    a belief with variables added by a plan body is always a new one; ``-b`` with variables
    removes the first belief that unifies (``Agent.brf``)."""

    def test_each_addition_is_a_new_belief(self) -> None:
        out = prints(
            "+p(X); +p(Y); +p(X)[a]; .count(p(_), N); .print(N)",
            "+p(X)[source(self)] <- .print(added).",
        )
        assert out == ["added", "added", "added", "3"]

    def test_a_ground_belief_added_again_is_not_new(self) -> None:
        assert prints("+p(1); +p(1); .count(p(_), N); .print(N)") == ["1"]

    def test_ground_arguments_with_a_variable_annotation_are_the_same_belief(self) -> None:
        # Jason's BeliefBase.add finds the belief by its arguments alone and imports the
        # annotations into it: only variables in the arguments make another belief
        assert prints("+p(1)[a(X)]; +p(1)[b(Y)]; .count(p(_), N); .print(N)") == ["1"]

    def test_removal_takes_the_first_that_unifies(self) -> None:
        out = prints("+p(X); +p(1); -p(_); .findall(A, p(A), L); .print(L)")
        assert out == ["[_1]"]  # p(1), added last, is first: it went

    def test_a_plan_term_without_variables_is_ground(self) -> None:
        out = prints("+t({ !a(1) }); +t({ !a(1) }); .count(t(_), N); .print(N)")
        assert out == ["1"]

    def test_copies_in_the_belief_base(self) -> None:
        bb = BeliefBase()
        lit = Struct("p", (Var("#1"),))
        bb, first = bb.add(lit, fresh=True)
        bb, second = bb.add(lit, fresh=True)
        assert first is not None and second is not None and len(bb) == 2
        bb, gone = bb.remove(lit)
        assert gone is not None and len(bb) == 1 and lit in bb
        bb, gone = bb.remove(lit)
        assert gone is not None and len(bb) == 0 and lit not in bb
        bb, _ = bb.add(lit)
        assert bb.add(lit)[1] is None  # not fresh: the same belief


# ---- .structure of an atom Jason keeps a literal ------------------------------------------------


class TestStructureOfAtoms:
    """Jason's parser turns arguments and list items into ``Atom``s, not the operands of a
    relational expression: ``Z = atom`` binds ``Z`` to a literal, a structure."""

    def test_an_atom_from_a_unification_is_a_structure(self) -> None:
        out = prints(
            "Z = atom; if (.structure(Z)) { .print(z_yes) } else { .print(z_no) }; "
            "if (.structure(atom)) { .print(a_yes) } else { .print(a_no) }; "
            "?p(X); if (.structure(X)) { .print(x_yes) } else { .print(x_no) }; "
            "if (Z == atom) { .print(equal) }",
            "p(atom).",
        )
        assert out == ["z_yes", "a_no", "x_no", "equal"]

    def test_plan_terms_are_literals_and_structures(self) -> None:
        out = prints(
            ".findall(T, .type({ @l +!p <- +p }, T), L1); .print(L1); "
            ".findall(T, .type({ a :- b }, T), L2); .print(L2); "
            ".findall(T, .type({ a; b }, T), L3); .print(L3); "
            ".findall(T, .type({ +!g(X) }, T), L4); .print(L4)"
        )
        assert out == [
            "[literal,structure,ground]",
            "[literal,structure,rule]",
            "[literal,structure,plan,ground]",
            "[literal,structure]",
        ]


# ---- plan terms --------------------------------------------------------------------------------


class TestPlanTerms:
    def test_equality_is_jasons_plan_equals(self) -> None:
        # labels are not compared; a context on the right must be the left's; `: true` is none
        out = prints(
            "Y = { +!p <- +p }; Z = { +!p : c <- +p }; T = { @l +!p : true <- +p }; "
            "if (Z == Y) { .print(zy) }; if (not Y == Z) { .print(not_yz) }; "
            "if (T == Y & Y == T) { .print(ty) }"
        )
        assert out == ["zy", "not_yz", "ty"]

    def test_a_body_taken_out_of_a_plan_shows_without_braces(self) -> None:
        out = prints(
            "P = {+!g <- .send(a, tell, x); b}; P = {+!T <- B}; .print(B); B = {H; R}; "
            '.print(H, " ", R); .substring(".send(", B, 0); X = {a; b}; .print(X)'
        )
        assert out == [".send(a,tell,x); b", ".send(a,tell,x) b", "{ a; b }"]


# ---- java.util.Random --------------------------------------------------------------------------


class TestJavaRandom:
    """``.set_random_seed`` + ``.random`` / ``math.random`` give Java's numbers."""

    def test_the_numbers_jason_gives_after_a_seed(self) -> None:
        out = prints(
            '.set_random_seed(20); R = math.random(10); .random(X); .random(Y); .print(R, " ", '
            'X, " ", Y); .set_random_seed(-7); .random([a,b,c,d,e,f,g],A,5); '
            ".findall(B, .random([a,b,c,d,e,f,g],B,8), L); "
            ".findall(C, .random([1,2,4,8],C,6), L2); .print(A, L, L2)"
        )
        assert out == [
            "7.320427537419555 0.20600366582289698 0.7938483742301582",
            "e[a,e,d,a,d,d,e,a][1,2,4,8,8,1]",
        ]

    def test_the_generator_is_javas_lcg(self) -> None:
        # new Random(0).nextInt() == -1155484576, and the next one -723955400
        state, out = java_next(java_seed(0), 32)
        assert out == -1155484576
        assert java_next(state, 32)[1] == -723955400
        step = FakeStep(rng=java_seed(42))
        assert next_double(step) == 0.7275636800328681  # new Random(42).nextDouble()
        step = FakeStep(rng=java_seed(42))
        assert [next_int(step, 10) for _ in range(5)] == [0, 3, 8, 4, 0]

    def test_draws_stay_in_range(self) -> None:
        step = FakeStep(rng=java_seed(7))
        assert all(0 <= next_int(step, 6) < 6 for _ in range(200))
        assert all(0 <= next_int(step, 1 << 20) < 1 << 20 for _ in range(50))
        assert all(0 <= next_double(step) < 1 for _ in range(50))


# ---- .suspend / .resume / .intend ---------------------------------------------------------------


class TestSuspendResume:
    """``suspend.java``/``resume.java`` call ``Intention.hasTrigger(g, un)`` with the internal
    action's unifier: the first intention found binds the goal's variables (anonymous ones too);
    ``intend.java`` leaves suspended intentions out."""

    def test_the_first_match_binds_the_goal(self) -> None:
        r = run(
            "!start.\n"
            "+!start <- !!g(1); !!g(2); !!g(3); .wait(20); .suspend(g(X)); .print(X);\n"
            "  .findall([I,S], .intention(I, S), L); .print(L); .resume(g(Y)); .print(Y).\n"
            "+!g(N) <- .wait(50); .print(done(N)).\n"
        )
        assert r.outputs == [
            "1",
            "[[1,running],[2,suspended],[3,waiting[reason(wait(3)[time(50)])]],"
            "[4,waiting[reason(wait(4)[time(50)])]]]",
            "1",
            "done(1)",
            "done(2)",
            "done(3)",
        ]

    def test_resume_with_an_anonymous_variable_resumes_one_goal(self) -> None:
        # Jason's patterns/queueplan: the goals run one after the other
        r = run(
            "!e.\n"
            "+!e <- for (.range(I, 0, 3)) { !!g(I) }; .wait(500); .count(run(_), N);\n"
            "  .print(count(N)).\n"
            "+!g(I) : not .intend(g(_)) <- +bel(I); .wait(50); -bel(I); +run(I);\n"
            "  .print(done(I)); !!resume(g(_)).\n"
            "+!g(I) <- .suspend; !!g(I).\n"
            "+!resume(G) <- .resume(G).\n"
        )
        assert r.outputs == ["done(0)", "done(1)", "done(2)", "done(3)", "count(4)"]

    def test_intend_leaves_suspended_intentions_out_and_desire_not(self) -> None:
        r = run(
            "!a. !k.\n+!a <- .suspend.\n"
            "+!k <- if (.intend(a)) { .print(intended) } else { .print(not_intended) };\n"
            "  if (.desire(a, I)) { .print(desired(I)) }.\n"
        )
        assert r.outputs == ["not_intended", "desired(1)"]

    def test_intend_answers_once_per_plan(self) -> None:
        r = run(
            "!g(1).\n+!g(1) <- !g(2); .print(x).\n"
            "+!g(2) <- .findall([N,I], .intend(g(N), I), L); .print(L).\n"
        )
        assert r.outputs == ["[[2,1],[1,1]]", "x"]


# ---- sleep events ------------------------------------------------------------------------------


class TestSleepEvents:
    """``TransitionSystem.sense``: an agent with plans for ``+jag_sleeping``/``+jag_awaking``
    gets the first when it can sleep, the second when something wakes it."""

    def test_sleeping_then_awaking_when_a_message_comes(self) -> None:
        import io

        from agentbox import api

        jag = api.load_agent(
            "!start.\n+!start <- .print(start).\n+jag_sleeping <- .print(sleeping).\n"
            "+jag_awaking <- .print(awaking).\n+hello[source(A)] <- .print(hello(A)).\n",
            "jag",
        )
        other = api.load_agent("!go.\n+!go <- .wait(100); .send(jag, tell, hello).\n", "other")
        out = io.StringIO()
        api.run([jag, other], out=out)
        assert out.getvalue().splitlines() == [
            "[jag] start",
            "[jag] sleeping",
            "[jag] awaking",
            "[jag] hello(other)",
            "[jag] sleeping",
        ]

    def test_no_sleep_events_without_plans_for_them(self) -> None:
        state = load_agent(parse_program("!g.\n+!g <- .print(a).\n", "t.asl"), "t")
        assert not state.plans.jag
        assert state.replace(events=(), running=()).idle()

    def test_an_agent_with_sleep_plans_is_not_idle_until_it_said_so(self) -> None:
        state = load_agent(parse_program("+jag_sleeping <- .print(zz).\n", "t.asl"), "t")
        assert state.plans.jag and not state.idle()
        r = run("+jag_sleeping <- .print(zz).\n")
        assert r.outputs == ["zz"]
        assert r.final.sleeping and r.final.idle()


def test_atoms_in_relations_are_equal_to_atoms() -> None:
    from agentbox.lang.parser import parse_formula

    f = parse_formula("Z = atom")
    assert f.right == atom("atom") and hash(f.right) == hash(atom("atom"))  # type: ignore[attr-defined]


# ---- code_src of a file read from a project -----------------------------------------------------


class TestSourceNames:
    """``SourcePath.fixPath``: Jason names a project's source files by URL — ``file:`` and the
    name as written when it is a file (``./a.asl`` stays so), else where the source folders
    had it; a file run on its own keeps its name."""

    def test_urls_of_an_agent_and_its_includes(self, tmp_path: Path) -> None:
        from agentbox.lang.parser import parse_file
        from agentbox.runtime.mas2j import source_urls

        (tmp_path / "inc").mkdir()
        (tmp_path / "inc" / "lib.asl").write_text("+!lib.\n")
        (tmp_path / "a.asl").write_text('{ include("lib.asl") }\n+!g.\n')
        program = parse_file(tmp_path / "a.asl", [str(tmp_path / "inc")])
        urls = source_urls(program, f"{tmp_path}/./a.asl")
        assert urls[program.source] == f"file:{tmp_path}/./a.asl"
        assert urls[str(tmp_path / "inc" / "lib.asl")] == f"file:{tmp_path}/inc/lib.asl"

    def test_code_src_in_a_project_run(self, tmp_path: Path) -> None:
        (tmp_path / "asl").mkdir()
        (tmp_path / "asl" / "boss.asl").write_text(
            '!go.\n+!go <- .create_agent(w, "./asl/w.asl").\n'
        )
        (tmp_path / "asl" / "w.asl").write_text(
            '!g.\n+!g <- .fail.\n-!g[code_src(S), code_line(L)] <- .print(S, ":", L).\n'
        )
        (tmp_path / "p.mas2j").write_text('MAS p { agents: boss; aslSourcePath: "asl"; }\n')
        done = subprocess.run(
            [sys.executable, "-m", "agentbox.cli", "run", "p.mas2j"],
            capture_output=True,
            text=True,
            timeout=60,
            cwd=tmp_path,
            env={**os.environ, "PYTHONPATH": str(ROOT)},
        )
        assert "[w] file:./asl/w.asl:2" in done.stdout.splitlines(), done.stdout + done.stderr

    def test_a_file_run_alone_keeps_its_name(self) -> None:
        r = run("!g.\n+!g <- .fail.\n-!g[code_src(S)] <- .print(S).\n")
        assert r.outputs == ["test.asl"]


# ---- anonymous variables in a question ---------------------------------------------------------


def test_an_answer_binds_the_anonymous_variables_of_a_question() -> None:
    """Jason's ``_`` is a variable: ``askOne t2(_)`` answered by a plan for ``+?t2(X)`` gives
    ``t2(20)`` (the suite's ``test_kqml_simple_send``)."""
    import io

    from agentbox import api

    maria = api.load_agent("vl(10).\n+?t2(X)[source(A)] : vl(Y) <- X = 10 + Y.\n", "maria")
    bob = api.load_agent("!go.\n+!go <- .send(maria, askOne, t2(_), A); .print(A).\n", "bob")
    out = io.StringIO()
    api.run([maria, bob], out=out)
    assert out.getvalue().splitlines() == ["[bob] t2(20)[source(maria)]"]


def test_list_rules_prints_the_rules_as_jason_logs_them() -> None:
    """``list_rules.java``: each rule of the belief base, ``Rule.toString``: the agent's own with
    ``source(self)``, the body as Jason writes formulas (Jason's own ``kqml::`` rules aside)."""
    out = prints(
        "+{n(X,Y) :- Y = X - 1}; .list_rules",
        "p(X,Y) :- Y = X + 1.\nb(1).\n",
    )
    assert sorted(out) == [
        "n(X,Y)[source(self)] :- (Y = (X-1))",
        "p(X,Y)[source(self)] :- (Y = (X+1))",
    ]
