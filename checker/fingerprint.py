"""64-bit state fingerprints and a compact open-addressing table keyed by them.

A fingerprint is the state's Python hash (64 bits on 64-bit builds; tuples and strings cache
theirs) xor-ed with a constant, so it costs almost nothing beyond the hash the model already
computes. Two distinct states with equal fingerprints make the search skip one of them; if the
hash behaves like a random function, the chance that any two of n distinct states collide is
about n²/2^65 (the birthday bound), which `collision_probability` reports. The table keeps keys
and values in two `array('Q')` with linear probing, 16 bytes per slot at load ≤ 0.7, so 23 to 46
bytes per stored fingerprint with its value.
"""

from __future__ import annotations

from array import array
from collections.abc import Hashable, Iterator

MASK64 = (1 << 64) - 1
SALT = 0x5851F42D4C957F2D  # keeps small-int hashes (0, 1, ...) away from the empty marker 0
PHI = 0x9E3779B97F4A7C15  # Fibonacci hashing spreads fingerprints over the slots
_MAX_LOAD = 0.7


def fingerprint(state: Hashable) -> int:
    """A nonzero 64-bit fingerprint of `state`."""
    fp = (hash(state) & MASK64) ^ SALT
    return fp or 1


def collision_probability(n: int) -> float:
    """Probability estimate that some two of `n` distinct states share a fingerprint."""
    return min(1.0, n * n / 2.0**65)


class FingerprintTable:
    """A map from nonzero 64-bit fingerprints to 64-bit unsigned values."""

    __slots__ = ("_count", "_keys", "_limit", "_mask", "_shift", "_vals")

    def __init__(self, capacity: int = 1 << 14) -> None:
        bits = max(4, (max(capacity, 16) - 1).bit_length())
        self._allocate(bits)
        self._count = 0

    def _allocate(self, bits: int) -> None:
        size = 1 << bits
        self._keys = array("Q", bytes(8 * size))
        self._vals = array("Q", bytes(8 * size))
        self._shift = 64 - bits
        self._mask = size - 1
        self._limit = int(size * _MAX_LOAD)

    def __len__(self) -> int:
        return self._count

    @property
    def nbytes(self) -> int:
        """Bytes held by the two arrays."""
        return 2 * 8 * len(self._keys)

    def insert(self, fp: int, value: int) -> bool:
        """Store `fp -> value` unless `fp` is present; True when it was absent."""
        keys = self._keys
        mask = self._mask
        i = ((fp * PHI) & MASK64) >> self._shift
        k = keys[i]
        while k:
            if k == fp:
                return False
            i = (i + 1) & mask
            k = keys[i]
        keys[i] = fp
        self._vals[i] = value
        self._count += 1
        if self._count > self._limit:
            self._grow()
        return True

    def get(self, fp: int) -> int | None:
        """The value stored for `fp`, or None."""
        keys = self._keys
        mask = self._mask
        i = ((fp * PHI) & MASK64) >> self._shift
        k = keys[i]
        while k:
            if k == fp:
                return self._vals[i]
            i = (i + 1) & mask
            k = keys[i]
        return None

    def set(self, fp: int, value: int) -> None:
        """Store `fp -> value`, replacing any previous value."""
        keys = self._keys
        mask = self._mask
        i = ((fp * PHI) & MASK64) >> self._shift
        k = keys[i]
        while k:
            if k == fp:
                self._vals[i] = value
                return
            i = (i + 1) & mask
            k = keys[i]
        keys[i] = fp
        self._vals[i] = value
        self._count += 1
        if self._count > self._limit:
            self._grow()

    def __contains__(self, fp: int) -> bool:
        return self.get(fp) is not None

    def items(self) -> Iterator[tuple[int, int]]:
        for k, v in zip(self._keys, self._vals, strict=True):
            if k:
                yield k, v

    def _grow(self) -> None:
        old_keys, old_vals = self._keys, self._vals
        self._allocate(64 - self._shift + 1)
        keys, vals, mask, shift = self._keys, self._vals, self._mask, self._shift
        for k, v in zip(old_keys, old_vals, strict=True):
            if k:
                i = ((k * PHI) & MASK64) >> shift
                while keys[i]:
                    i = (i + 1) & mask
                keys[i] = k
                vals[i] = v
