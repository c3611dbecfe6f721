"""Properties of unification and of the reasoning cycle, checked with hypothesis.

Unification (``agentbox.semantics.terms``): symmetric, its result idempotent, and it makes the
two terms equal — for terms without annotations, since annotations unify by inclusion, which is
not symmetric (a property of its own below). The cycle: a function of its inputs under a
deterministic selection, and the all-choices selection covers Jason's choice.
"""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from agentbox.lang.ast import ListTerm, Number, String, Struct, Term, Var, atom
from agentbox.lang.order import sorted_annots
from agentbox.lang.parser import parse_program, parse_term
from agentbox.semantics.cycle import JASON, cycle, run_cycle
from agentbox.semantics.loader import load_agent
from agentbox.semantics.selection import AllChoices, Selection
from agentbox.semantics.state import AgentState
from agentbox.semantics.step import Transition
from agentbox.semantics.terms import resolve, unify

FAST = settings(max_examples=300, deadline=None, database=None)
RUNS = settings(max_examples=100, deadline=None, database=None)

# ---- terms ---------------------------------------------------------------------------------

VARS = ("X", "Y", "Z")
variables = st.sampled_from(VARS).map(Var)
leaves: st.SearchStrategy[Term] = st.one_of(
    st.sampled_from(("a", "b", "c")).map(atom),
    st.sampled_from((0, 1, 2, 1.0, 0.5)).map(Number),
    st.sampled_from(("s", "")).map(String),
    variables,
    variables,
)


def _compound(children: st.SearchStrategy[Term]) -> st.SearchStrategy[Term]:
    args = st.lists(children, min_size=1, max_size=3).map(tuple)
    return st.one_of(
        st.builds(
            lambda f, a, neg: Struct(f, a, (), neg),
            st.sampled_from(("f", "g")),
            args,
            st.booleans(),
        ),
        st.builds(
            ListTerm,
            st.lists(children, max_size=3).map(tuple),
            st.one_of(st.none(), variables),
        ),
    )


# small terms without annotations, arithmetic or functions (all unify by structure)
terms = st.recursive(leaves, _compound, max_leaves=8)


@FAST
@given(terms, terms)
def test_unification_is_symmetric(a: Term, b: Term) -> None:
    ab = unify(a, b, {})
    ba = unify(b, a, {})
    assert (ab is None) == (ba is None)
    for s in (ab, ba):
        if s is not None:
            assert resolve(a, s) == resolve(b, s)


@FAST
@given(terms, terms)
def test_the_unifier_makes_the_two_terms_equal(a: Term, b: Term) -> None:
    s = unify(a, b, {})
    if s is not None:
        assert resolve(a, s) == resolve(b, s)


@FAST
@given(terms, terms, terms)
def test_applying_the_unifier_twice_is_applying_it_once(a: Term, b: Term, t: Term) -> None:
    s = unify(a, b, {})
    if s is None:
        return
    for x in (a, b, t):
        once = resolve(x, s)
        assert resolve(once, s) == once


@FAST
@given(terms, terms, terms, terms)
def test_unification_extends_the_substitution_it_is_given(
    a: Term, b: Term, c: Term, d: Term
) -> None:
    s1 = unify(a, b, {})
    if s1 is None:
        return
    s2 = unify(c, d, s1)
    if s2 is None:
        return
    assert resolve(a, s2) == resolve(b, s2)
    assert resolve(c, s2) == resolve(d, s2)


@FAST
@given(terms)
def test_a_term_unifies_with_itself_binding_nothing(t: Term) -> None:
    assert unify(t, t, {}) == {}


@FAST
@given(terms)
def test_the_anonymous_variable_unifies_with_anything_binding_nothing(t: Term) -> None:
    assert unify(Var("_"), t, {}) == {}
    assert unify(t, Var("_"), {}) == {}


@FAST
@given(variables, terms)
def test_a_variable_does_not_unify_with_a_compound_term_containing_it(v: Var, t: Term) -> None:
    compound = Struct("f", (t, v))
    assert unify(v, compound, {}) is None
    assert unify(compound, v, {}) is None


# ---- annotations: unification by inclusion --------------------------------------------------

annotation_sets = st.frozensets(
    st.sampled_from(
        (atom("a"), atom("b"), Struct("source", (atom("self"),)), Struct("n", (Number(1),)))
    ),
    max_size=4,
)


@FAST
@given(annotation_sets, annotation_sets)
def test_annotations_unify_when_the_first_are_included_in_the_second(
    mine: frozenset[Term], theirs: frozenset[Term]
) -> None:
    p = Struct("p", (atom("x"),), sorted_annots(mine))
    q = Struct("p", (atom("x"),), sorted_annots(theirs))
    assert (unify(p, q, {}) is not None) == (mine <= theirs)


def test_the_annotation_subset_rule_is_not_symmetric() -> None:
    small = parse_term("p[a]")
    large = parse_term("p[a,b]")
    assert unify(small, large, {}) is not None
    assert unify(large, small, {}) is None
    # a variable annotation takes the first annotation that unifies
    s = unify(parse_term("p[X]"), large, {})
    assert s is not None and resolve(Var("X"), s) == atom("a")
    assert unify(large, parse_term("p[X]"), {}) is None


# ---- the cycle -------------------------------------------------------------------------------

PROGRAMS = (
    # goals, subgoals with results, tail calls, failures handled and not
    """
    !start.
    +!start <- !!count(0); !work(R); .print(R).
    +!count(N) : N < 3 <- +n(N); !count(N + 1).
    +!count(N) <- -+done(N).
    +!work(R) <- ?n(X); R = X * 10.
    -!work(R) <- .print(no_n).
    """,
    # percepts, actions, belief plans
    """
    +p(X) <- act(X); +seen(X).
    -p(X) : seen(X) <- -seen(X); act(lost).
    +q <- !!react.
    +!react <- .print(q); act(q).
    -!react[error(E)] <- .print(E).
    """,
    # atomic plans, control statements, concurrent intentions
    """
    !a. !b.
    @pa[atomic] +!a <- .print(a1); act(a); .print(a2).
    +!b <- for (.member(X, [1, 2])) { +m(X) }; while (m(Y) & Y > 0) { -m(Y) }; .print(b).
    +m(X) : X > 1 <- .print(big).
    """,
    # several applicable plans, several events at once, test-goal plans
    """
    v(1). v(2).
    !g(1). !g(2).
    +!g(X) : v(X) & X > 1 <- .print(two); ?w(X).
    +!g(X) : v(X) <- .print(one, X).
    +!g(_) <- .print(any).
    +?w(X) <- +w(X).
    +p(_) <- .print(p).
    +q <- .print(q).
    """,
)

PERCEPTS = (parse_term("p(1)"), parse_term("p(2)"), parse_term("q"))


def load(src: str) -> AgentState:
    return load_agent(parse_program(src, "prop.asl"), "ag")


@st.composite
def scenarios(draw: st.DrawFn) -> tuple[str, list[tuple | None], list[bool]]:
    """A program (hand-written or generated), the percepts of each cycle (None: no
    perception that cycle) and whether each action succeeds."""
    src = draw(st.one_of(st.sampled_from(PROGRAMS), programs()))
    n = draw(st.integers(4, 14))
    percepts = draw(
        st.lists(
            st.one_of(
                st.none(),
                st.lists(st.sampled_from(PERCEPTS), max_size=3, unique=True).map(tuple),
            ),
            min_size=n,
            max_size=n,
        )
    )
    outcomes = draw(st.lists(st.booleans(), min_size=20, max_size=20))
    return src, percepts, outcomes


FORMULAS = (
    "+b({n})",
    "-b({n})",
    "-+c({n})",
    "!g{k}",
    "!!g{k}",
    "?b(X)",
    "act({n})",
    ".print({n})",
    "X = {n} + 1",
    "X > {n}",
    "if (b({n})) {{ .print(yes) }} else {{ +b({n}) }}",
    "for (b(Y)) {{ .print(Y) }}",
)
TRIGGERS = ("+!g{k}", "+!g{k}", "-!g{k}", "+b(X)", "-b(X)", "+p(X)", "-p(X)", "+q")
CONTEXTS = ("", "", " : b({n})", " : not b({n})", " : c(X)")


@st.composite
def programs(draw: st.DrawFn) -> str:
    """A small random program over goals g0..g2 and beliefs b/1, c/1 (and percepts p/1, q)."""
    k = st.integers(0, 2)
    n = st.integers(0, 2)

    def fill(template: str) -> str:
        return template.format(k=draw(k), n=draw(n))

    plans = []
    for _ in range(draw(st.integers(1, 5))):
        head = fill(draw(st.sampled_from(TRIGGERS))) + fill(draw(st.sampled_from(CONTEXTS)))
        body = [fill(draw(st.sampled_from(FORMULAS))) for _ in range(draw(st.integers(0, 3)))]
        plans.append(f"{head} <- {'; '.join(body)}." if body else f"{head}.")
    initial = [f"!g{draw(k)}." for _ in range(draw(st.integers(0, 2)))]
    initial += [f"b({draw(n)})." for _ in range(draw(st.integers(0, 2)))]
    return "\n".join(initial + plans)


def runs(
    state: AgentState,
    percepts: list[tuple | None],
    outcomes: list[bool],
    selection: Selection = JASON,
) -> list[tuple[AgentState, tuple | None, list[tuple[int, bool, str]], Transition, AgentState]]:
    """Run a scenario: for each cycle the state before, its inputs, the transition and the
    successor; actions succeed or fail as ``outcomes`` say."""
    out = []
    feedback: list[tuple[int, bool, str]] = []
    k = 0
    for p in percepts:
        t, nxt = run_cycle(state, selection, percepts=p, feedback=feedback)
        out.append((state, p, feedback, t, nxt))
        feedback = []
        for a in t.actions:
            pa = next(x for x in nxt.pending if x.action is a)
            ok = outcomes[k % len(outcomes)]
            k += 1
            feedback.append((pa.aid, ok, "" if ok else "failed"))
        state = nxt
    return out


@RUNS
@given(scenarios())
def test_a_cycle_is_a_function_of_its_state_and_inputs(
    scenario: tuple[str, list[tuple | None], list[bool]],
) -> None:
    src, percepts, outcomes = scenario
    start = load(src)
    first = runs(start, percepts, outcomes)
    second = runs(start, percepts, outcomes)
    for (b1, _, _, t1, s1), (b2, _, _, t2, s2) in zip(first, second, strict=True):
        assert b1 == b2 and hash(b1) == hash(b2)
        assert s1 == s2 and hash(s1) == hash(s2)
        assert t1.rules == t2.rules
        assert t1.actions == t2.actions and t1.outputs == t2.outputs


@RUNS
@given(scenarios())
def test_perceiving_a_list_or_a_cached_tuple_gives_the_same_successor(
    scenario: tuple[str, list[tuple | None], list[bool]],
) -> None:
    src, percepts, outcomes = scenario
    for before, p, feedback, _, after in runs(load(src), percepts, outcomes):
        if p is None:
            continue
        _, again = run_cycle(before, percepts=list(p), feedback=feedback)
        assert again == after and hash(again) == hash(after)


def covers_jason(selection: AllChoices, scenario: tuple[str, list, list[bool]]) -> None:
    src, percepts, outcomes = scenario
    for before, p, feedback, _, after in runs(load(src), percepts, outcomes):
        successors = [s for _, s in cycle(before, selection, percepts=p, feedback=feedback)]
        assert after in successors
        assert hash(after) in {hash(s) for s in successors}


@RUNS
@given(scenarios())
def test_all_intention_choices_include_jasons_successor(
    scenario: tuple[str, list, list[bool]],
) -> None:
    covers_jason(AllChoices(intentions=True), scenario)


@RUNS
@given(scenarios())
def test_all_choices_include_jasons_successor(scenario: tuple[str, list, list[bool]]) -> None:
    covers_jason(AllChoices(events=True, options=True, intentions=True), scenario)


# Jason's default option selection (TransitionSystem.applyFindOp) tests the plans' contexts in
# order and stops at the first applicable plan; AllChoices(options=True) tests every context, and
# each successor keeps only what testing the contexts up to its own plan did (a context that
# draws a random number advances the generator only in the successors of the later plans).
def test_all_option_choices_include_jasons_successor_when_a_context_draws_a_random_number() -> None:
    state = load("!g. +!g <- .print(a). +!g : .random(X) & X < 2 <- .print(b).")
    _, jason = run_cycle(state)
    successors = [s for _, s in cycle(state, AllChoices(options=True))]
    assert len(successors) == 2
    assert jason in successors


def test_all_choices_offer_every_intention_event_and_option() -> None:
    state = load("!a. !b. +!a <- .print(a1); .print(a2). +!b <- .print(b1). +!b <- .print(b2).")
    _, s1 = run_cycle(state)  # a is running, !b pending
    assert len(cycle(s1, AllChoices(intentions=False))) == 1
    # options for !b: two plans; then the running intentions to choose from
    succ = cycle(s1, AllChoices(options=True, intentions=True))
    assert sorted(t.outputs for t, _ in succ) == [("a2",), ("a2",), ("b1",), ("b2",)]
    # running b's one-formula plan, whichever it is, leaves the same state
    assert len({s for _, s in succ}) == 3
