"""The persistent map behaves like a dict, and old versions are unaffected by updates."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from agentbox.semantics.pmap import PMap


class Colliding:
    """Keys with equal hashes, to exercise collision nodes."""

    def __init__(self, n: int) -> None:
        self.n = n

    def __hash__(self) -> int:
        return 42

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Colliding) and other.n == self.n


keys = st.one_of(st.integers(-50, 50), st.text(max_size=3), st.integers(0, 5).map(Colliding))
ops = st.lists(st.tuples(st.booleans(), keys, st.integers()), max_size=80)


@settings(max_examples=400, deadline=None)
@given(ops)
def test_matches_a_dict(operations: list) -> None:
    m: PMap = PMap()
    d: dict = {}
    history = []
    for is_set, k, v in operations:
        history.append((m, dict(d)))
        if is_set:
            m = m.set(k, v)
            d[k] = v
        else:
            m = m.delete(k)
            d.pop(k, None)
        assert len(m) == len(d)
        assert dict(m.items()) == d
        for key in d:
            assert m[key] == d[key] and key in m
    for old, snapshot in history:  # persistence: earlier versions unchanged
        assert dict(old.items()) == snapshot


@given(st.dictionaries(st.integers(), st.integers(), max_size=40))
def test_equality_and_hash_ignore_insertion_order(d: dict) -> None:
    a: PMap = PMap()
    for k, v in d.items():
        a = a.set(k, v)
    b: PMap = PMap()
    for k, v in reversed(list(d.items())):
        b = b.set(k, v)
    assert a == b and hash(a) == hash(b)


def test_large_and_shared() -> None:
    m: PMap = PMap()
    for i in range(5000):
        m = m.set(i, i * i)
    m2 = m.set(10, -1)
    assert m[10] == 100 and m2[10] == -1 and len(m2) == 5000
    assert m.get(99999) is None and m.get(99999, 7) == 7
    for i in range(0, 5000, 2):
        m = m.delete(i)
    assert len(m) == 2500 and sorted(m.keys())[:3] == [1, 3, 5]
