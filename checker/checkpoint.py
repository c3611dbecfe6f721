"""Checkpoints of a long breadth-first search, and resuming from them after a kill.

Between two levels of the partitioned search (`checker.parallel`) each worker writes the
fingerprints it owns, with their parents, and the states of the level it is about to expand;
then `meta.json` names that generation, with the counts so far. Every file is written under a
temporary name and renamed (atomic on POSIX), and `meta.json` last, so a kill at any moment
leaves the previous complete checkpoint in place. `--resume DIR` loads it and continues:
the search then ends with the same verdict and counts as an uninterrupted one.

States are pickled with the objects of the initial states (plans, compiled code, the world's
tables) replaced by their position in a walk of the initial states, which the resumed
process repeats on its own copy of the system: they are stored once, not per state, and
compiled closures need not pickle. Fingerprints are Python hashes, so both runs must hash
alike: the same hash seed, and (under Python 3.11, where `hash(None)` is `None`'s address, so
that every term with a `None` field hashes differently in another process) the same address
of `None`, which a process gets by running without address-space randomisation. The command
lines re-run themselves so (`fix_hash_seed`); the checkpoint records the seed and a probe
hash that holds a `None`, and refuses to resume where either differs.
"""

from __future__ import annotations

import ctypes
import io
import json
import os
import pickle
import random
import sys
import time
from array import array
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from checker.system import TransitionSystem

PROBE = ("checker-checkpoint-probe", None)  # its hash: the seed's and None's address
_PRIMITIVE = (str, bytes, int, float, bool, type(None), complex, type)
_CONTAINERS = (tuple, list, dict, set, frozenset)
ADDR_NO_RANDOMIZE = 0x0040000  # Linux's personality flag (sys/personality.h)


class CheckpointError(ValueError):
    """A checkpoint that cannot be written or resumed (bad directory, other problem or seed)."""


def hash_seed() -> str | None:
    """The hash seed this process runs under, or None when it is random."""
    seed = os.environ.get("PYTHONHASHSEED")
    return seed if seed not in (None, "", "random") else None


class _Walk(pickle.Pickler):
    """Numbers every object of the initial states in pickling order (callables not entered)."""

    def __init__(self, table: dict[int, int], keep: list[Any]) -> None:
        super().__init__(io.BytesIO(), protocol=pickle.HIGHEST_PROTOCOL)
        self.table = table
        self.keep = keep

    def persistent_id(self, obj: Any) -> Any:
        if isinstance(obj, _PRIMITIVE) or id(obj) in self.table:
            return None
        self.table[id(obj)] = len(self.keep)
        self.keep.append(obj)
        if callable(obj):  # functions, and closures compiled by mypyc (objects with __call__)
            return len(self.keep) - 1
        return None


class _Shared:
    """The objects of a system's initial states, by position (the same in every process)."""

    def __init__(self, initial: Iterable[Any]) -> None:
        self.table: dict[int, int] = {}
        self.objects: list[Any] = []
        _Walk(self.table, self.objects).dump(list(initial))
        self.signature = hash(tuple(_sign(o) for o in self.objects))


def _sign(obj: Any) -> object:
    """What identifies an object across processes: its type, and its hash when that is a
    value's (so that a walk in another order is detected, never read back wrongly)."""
    kind = type(obj)
    if kind in _CONTAINERS:  # their members are walked, and signed, one by one (a tuple's
        return (kind.__qualname__, len(obj))  # hash may hold an object's address)
    hashing: object = kind.__hash__
    if hashing is object.__hash__ or hashing is None:
        return kind.__qualname__
    try:
        return (kind.__qualname__, hash(obj))
    except TypeError:
        return kind.__qualname__


_SHARED: dict[int, _Shared] = {}


def prepare(ts: TransitionSystem[Any]) -> None:
    """Number the objects of `ts`'s initial states now, before the search fills any cache
    they hold (a resumed process numbers them afresh, too)."""
    _shared(ts)


def _shared(ts: TransitionSystem[Any]) -> _Shared:
    got = _SHARED.get(id(ts))
    if got is None:
        got = _SHARED[id(ts)] = _Shared(ts.initial_states())
    return got


class _Dump(pickle.Pickler):
    def __init__(self, fh: Any, shared: _Shared) -> None:
        super().__init__(fh, protocol=pickle.HIGHEST_PROTOCOL)
        self.shared = shared

    def persistent_id(self, obj: Any) -> Any:
        if isinstance(obj, _PRIMITIVE):
            return None
        return self.shared.table.get(id(obj))


class _Load(pickle.Unpickler):
    def __init__(self, fh: Any, shared: _Shared) -> None:
        super().__init__(fh)
        self.shared = shared

    def persistent_load(self, pid: Any) -> Any:
        return self.shared.objects[pid]


def dump_states(ts: TransitionSystem[Any], states: list[Any]) -> bytes:
    """`states` pickled as a checkpoint pickles them, for another worker whose system is built
    the same way (`load_states`): a worker hands part of its level to an idle one."""
    shared = _shared(ts)
    buf = io.BytesIO()
    _Dump(buf, shared).dump((shared.signature, states))
    return buf.getvalue()


def load_states(ts: TransitionSystem[Any], data: bytes) -> list[Any]:
    """Read back what `dump_states` wrote (in a system built the same way)."""
    shared = _shared(ts)
    sign, states = _Load(io.BytesIO(data), shared).load()
    if sign != shared.signature:
        raise CheckpointError(
            "the workers' systems are not built the same way: their states cannot be exchanged"
        )
    return list(states)


def _atomic_write(path: Path, data: bytes) -> None:
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "wb") as fh:
        fh.write(data)
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)


def save_worker(
    path: str, ts: TransitionSystem[Any], owned: dict[int, int], frontier: list[tuple[int, Any]]
) -> int:
    """Write a worker's owned fingerprints (with parents) and its level; returns bytes."""
    fps = array("Q", owned.keys()).tobytes()
    parents = array("Q", owned.values()).tobytes()
    level = io.BytesIO()
    _Dump(level, _shared(ts)).dump(frontier)
    sign = _shared(ts).signature
    data = pickle.dumps((fps, parents, level.getvalue(), sign), protocol=pickle.HIGHEST_PROTOCOL)
    _atomic_write(Path(path), data)
    return len(data)


def load_worker(path: str, ts: TransitionSystem[Any]) -> tuple[dict[int, int], list[Any]]:
    """Read back what `save_worker` wrote."""
    with open(path, "rb") as fh:
        fps_b, parents_b, level, sign = pickle.load(fh)
    if sign != _shared(ts).signature:
        raise CheckpointError(
            "the system's initial states are not built the same way in this process as in the "
            "checkpointed one: its states cannot be read back"
        )
    fps, parents = array("Q"), array("Q")
    fps.frombytes(fps_b)
    parents.frombytes(parents_b)
    frontier = _Load(io.BytesIO(level), _shared(ts)).load()
    return dict(zip(fps, parents, strict=True)), frontier


class Checkpointer:
    """Writes a checkpoint of the search into `directory` every `every` seconds."""

    def __init__(self, directory: str | os.PathLike[str], key: str, every: float = 60.0) -> None:
        self.dir = Path(directory)
        try:
            self.dir.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise CheckpointError(f"--checkpoint {directory}: {e.strerror or e}") from None
        if hash_seed() is None:
            raise CheckpointError("checkpoints need a fixed hash seed (set PYTHONHASHSEED)")
        self.key = key
        self.every = every
        self.generation = 0
        self.last = time.monotonic()
        self.written = 0
        meta = self.dir / "meta.json"
        if meta.exists():  # continuing a resumed search: keep numbering after it
            self.generation = int(json.loads(meta.read_text()).get("generation", 0))

    def due(self) -> bool:
        return time.monotonic() - self.last >= self.every

    def write(
        self, backend: Any, states: int, transitions: int, depth: int, seconds: float
    ) -> None:
        """Have every worker save its share, then name the new generation in meta.json."""
        gen = self.generation + 1
        files = [str(self.dir / f"worker{i}.{gen}") for i in range(backend.count)]
        backend.call("save", [(f,) for f in files])
        meta = {
            "key": self.key,
            "generation": gen,
            "workers": backend.count,
            "states": states,
            "transitions": transitions,
            "depth": depth,
            "seconds": seconds,
            "seed": hash_seed(),
            "probe": hash(PROBE),
            "status": "running",
        }
        _atomic_write(self.dir / "meta.json", json.dumps(meta, indent=1).encode())
        for old in self.dir.glob("worker*.*"):
            if not old.name.endswith(f".{gen}"):
                old.unlink(missing_ok=True)
        self.generation = gen
        self.written += 1
        self.last = time.monotonic()

    def finish(self, status: str) -> None:
        """Mark the checkpoint as belonging to a finished search."""
        meta = self.dir / "meta.json"
        if meta.exists():
            doc = json.loads(meta.read_text())
            doc["status"] = status
            _atomic_write(meta, json.dumps(doc, indent=1).encode())


class Resumed:
    """A checkpoint read back: the counts so far and each worker's file."""

    def __init__(self, directory: str | os.PathLike[str], key: str, workers: int) -> None:
        self.dir = Path(directory)
        try:
            meta = json.loads((self.dir / "meta.json").read_text())
        except (OSError, ValueError) as e:
            raise CheckpointError(f"--resume {directory}: no checkpoint there ({e})") from None
        if meta.get("key") != key:
            raise CheckpointError(
                f"--resume {directory}: the checkpoint is of another check ({meta.get('key')})"
            )
        if meta.get("seed") != hash_seed():
            raise CheckpointError(
                f"--resume {directory}: written under PYTHONHASHSEED={meta.get('seed')}; "
                "resume under the same seed"
            )
        if meta.get("probe") != hash(PROBE):
            raise CheckpointError(
                f"--resume {directory}: this process hashes differently from the one that "
                "wrote it (address-space randomisation: resume with the command line, which "
                "turns it off, or under `setarch -R`)"
            )
        if meta.get("workers") != workers:
            raise CheckpointError(
                f"--resume {directory}: written with {meta.get('workers')} workers; "
                f"resume with --workers {meta.get('workers')}"
            )
        self.generation = int(meta["generation"])
        self.states = int(meta["states"])
        self.transitions = int(meta["transitions"])
        self.depth = int(meta["depth"])
        self.seconds = float(meta["seconds"])
        self.workers = workers

    def worker_file(self, index: int) -> str:
        return str(self.dir / f"worker{index}.{self.generation}")


def _personality(persona: int) -> int | None:
    """Linux's personality(2): sets it, or with 0xFFFFFFFF reads it; None where there is none."""
    if not sys.platform.startswith("linux"):
        return None
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        got = int(libc.personality(ctypes.c_ulong(persona)))
    except (OSError, AttributeError):
        return None
    return None if got == -1 else got


def fix_hash_seed(wanted: str | None) -> None:
    """Re-run this process's command under hash seed `wanted` (or a fresh fixed one) and, on
    Linux, without address-space randomisation, unless it already runs so: checkpoints hold
    fingerprints, which are hashes (module docstring)."""
    current = hash_seed()
    seeded = current is not None and (wanted is None or wanted == current)
    persona = _personality(0xFFFFFFFF)
    relayout = False  # whether a re-run would place None elsewhere than now, for good
    if persona is not None and not persona & ADDR_NO_RANDOMIZE:
        _personality(persona | ADDR_NO_RANDOMIZE)  # takes effect at the next execve
        after = _personality(0xFFFFFFFF)
        relayout = after is not None and bool(after & ADDR_NO_RANDOMIZE)
    if seeded and not relayout:
        return
    env = dict(os.environ, PYTHONHASHSEED=wanted or current or str(random.randrange(1, 2**32 - 1)))
    sys.stdout.flush()
    sys.stderr.flush()
    os.execve(sys.executable, [sys.executable, *sys.orig_argv[1:]], env)


def seed_in(directory: str | os.PathLike[str]) -> str | None:
    """The hash seed a checkpoint was written under (for a command line to re-run with)."""
    try:
        seed = json.loads((Path(directory) / "meta.json").read_text()).get("seed")
    except (OSError, ValueError):
        return None
    return seed if isinstance(seed, str) else None
