"""Cross-checks against SPIN: automata against `spin -f`, verdicts against `pan -a` / `-a -f`.

Skipped when `spin` or a C compiler is missing. Every disagreement is a bug in the checker (or
in the encoding here) and fails the test with the offending case printed.
"""

from __future__ import annotations

import random
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest
from checker_testlib import (
    GCC,
    NO_SPIN_REASON,
    SPIN,
    Case,
    case_claim_formula,
    compile_pan,
    initial_cases,
    parse_never_claim,
    promela_for_cases,
    random_formula,
    random_graph,
    random_lasso,
    run_pan,
    spin_never,
    to_spin,
)

from checker import Fairness, check, holds_on_lasso, translate
from checker.ltl.syntax import Formula, render

pytestmark = pytest.mark.skipif(SPIN is None or GCC is None, reason=NO_SPIN_REASON)

LABELS = ("l0", "l1", "l2")
PROPS = ("a", "b")


def _translate_all(texts: list[str], timeout: float = 2.0) -> list[str | None]:
    with ThreadPoolExecutor(max_workers=2) as pool:
        return list(pool.map(lambda t: spin_never(t, timeout), texts))


def test_automata_agree_with_spin_never_claims() -> None:
    rng = random.Random(7)
    candidates = [random_formula(rng, rng.randint(1, 4), allow_next=False) for _ in range(340)]
    claims = _translate_all([to_spin(f) for f in candidates])
    checked = 0
    disagreements = []
    for f, never in zip(candidates, claims, strict=True):
        if never is None:
            continue  # SPIN's translator timed out on this one
        checked += 1
        mine = translate(f)
        spin = parse_never_claim(never)
        for _ in range(25):
            prefix, cycle = random_lasso(rng, PROPS)
            expected = holds_on_lasso(f, prefix, cycle)
            ours, theirs = mine.accepts(prefix, cycle), spin.accepts(prefix, cycle)
            if not ours == theirs == expected:
                disagreements.append((render(f), prefix, cycle, expected, ours, theirs))
                break
    assert checked >= 300, f"only {checked} formulas translated by SPIN"
    assert not disagreements, disagreements[:5]


def _batch(seed: int, n_graphs: int, tmp: Path) -> tuple[int, int, list[object]]:
    """Check n_graphs random graphs x 4 formulas each way; returns (pairs, verdicts, bad).

    Each (graph, formula) is checked three ways: without fairness against `pan -a`, with weak
    fairness on every label against `pan -a -f`, and with one or two random weak/strong label
    constraints against `pan -a` on the formula `fairness -> property` (the constraint
    encoded with `en_`/`tk_` atoms). Formulas whose SPIN translation is too slow are skipped.
    """
    rng = random.Random(seed)
    graphs = [random_graph(rng) for _ in range(n_graphs)]
    cases: list[Case] = []
    for g in graphs:
        cases.extend(initial_cases(g))
    case_ids = {id(c): k for k, c in enumerate(cases)}
    # (graph, formula, fairness, pan -f?, claim names); claims: name -> SPIN formula
    checks: list[tuple[int, Formula, list[Fairness], bool, list[str]]] = []
    claim_text: dict[str, str] = {}
    for gi, g in enumerate(graphs):
        mine = [case_ids[id(c)] for c in cases if c.graph is g]
        present = sorted({lb for out in g.succ.values() for lb, _ in out})
        for j in range(4):
            f = random_formula(rng, rng.randint(1, 3), allow_next=False)
            plain = []
            for k in mine:
                name = f"c{k}_{j}"
                body = to_spin(f, lambda a, k=k: f"p_{a}_{k}")
                claim_text[name] = case_claim_formula(k, body)
                plain.append(name)
            checks.append((gi, f, [], False, plain))
            checks.append((gi, f, [Fairness("weak", lb) for lb in present], True, plain))
            n_fair = 2 if rng.random() < 0.3 else 1
            fair = [
                Fairness(rng.choice(["weak", "strong"]), lb) for lb in rng.sample(LABELS, n_fair)
            ]
            encoded = []
            for k in mine:
                ants = " && ".join(
                    (
                        f"((<>[] en_{c.label_pattern}_{k}) -> ([]<> tk_{c.label_pattern}))"
                        if c.kind == "weak"
                        else f"(([]<> en_{c.label_pattern}_{k}) -> ([]<> tk_{c.label_pattern}))"
                    )
                    for c in fair
                )
                name = f"f{k}_{j}"
                body = f"({ants}) -> ({to_spin(f, lambda a, k=k: f'p_{a}_{k}')})"
                claim_text[name] = case_claim_formula(k, body)
                encoded.append(name)
            checks.append((gi, f, fair, False, encoded))
    names = sorted(claim_text)
    nevers = {n: spin_never(claim_text[n], 1.0) for n in names}
    usable = [c for c in checks if all(nevers[n] is not None for n in c[4])]
    needed = sorted({n for c in usable for n in c[4]})
    model = promela_for_cases(cases, PROPS, LABELS, [(n, nevers[n] or "") for n in needed])
    pan = compile_pan(tmp, model)
    bad: list[object] = []
    pairs = set()
    for gi, f, fair, weak_f, claim_names in usable:
        g = graphs[gi]
        store = rng.choice(["full", "fingerprint"])
        text = to_spin(f) if rng.random() < 0.5 else render(f)  # both spellings parse
        ours = check(g, ltl=text, fairness=fair, store=store, progress=False).holds
        theirs = all(run_pan(pan, n, weak_f) for n in claim_names)
        pairs.add((gi, render(f)))
        if ours != theirs:
            bad.append((render(f), [str(x) for x in fair], weak_f, ours, theirs, g.to_json()))
    return len(pairs), len(usable), bad


def test_verdicts_agree_with_pan(tmp_path: Path) -> None:
    with ThreadPoolExecutor(max_workers=2) as pool:
        results = list(pool.map(lambda b: _batch(11 + b, 16, tmp_path / f"batch{b}"), range(4)))
    pairs = sum(r[0] for r in results)
    verdicts = sum(r[1] for r in results)
    bad = [e for r in results for e in r[2]]
    print(
        f"SPIN cross-check: {pairs} graph x formula pairs, {verdicts} verdicts, {len(bad)} disagreements"
    )
    assert pairs >= 200
    assert not bad, bad[:3]
