"""The partitioned search of `checker.parallel` on a Ray cluster (the optional extra
``agentbox[cluster]``, PyPI ``ray``).

Each worker is a Ray actor running `PartitionWorker`; Ray schedules the actors on the
cluster's nodes, moves the fingerprint batches between them through its object store and
reports a dead actor as an error. The actors build their own copy of the system with the
search's factory, which Ray pickles (cloudpickle): agent states themselves never travel.
Fingerprints are Python hashes, so every actor runs under one hash seed, set through Ray's
runtime environment (``PYTHONHASHSEED``); the driver's own seed does not matter, as it
replays counterexamples by successor index.

``address`` is a running cluster's address (``ray start --head`` prints it; ``ray://`` for a
client connection) or ``auto``, which joins the cluster of this machine if one runs and
otherwise starts a local one for the duration of the check.
"""

from __future__ import annotations

import importlib
import importlib.util
import os
from collections.abc import Sequence
from typing import Any

from checker.ltl.syntax import Formula
from checker.parallel import Factory, PartitionWorker


class ClusterError(RuntimeError):
    """Ray is missing, or the cluster could not be reached."""


ray: Any = None  # the module, imported on first use (it takes a second to import)


def _import_ray() -> Any:
    global ray
    if ray is None:
        try:
            ray = importlib.import_module("ray")
        except ImportError:  # the optional extra is not installed
            raise ClusterError("--cluster needs Ray: pip install 'agentbox[cluster]'") from None
    return ray


CLUSTER_SEED = "0"
"""The hash seed of every actor when the driver runs without a fixed one."""


def available() -> bool:
    """Whether Ray is installed."""
    return importlib.util.find_spec("ray") is not None


class RayPool:
    """`count` actors on the Ray cluster at `address` (``auto``: this machine's, or a new
    local one); with `count` 0, one actor per CPU of the cluster."""

    def __init__(
        self,
        address: str,
        count: int,
        factory: Factory,
        invariant: Formula | None,
        deadlock: bool,
    ) -> None:
        _import_ray()
        self.started = False
        if not ray.is_initialized():
            try:
                if address == "auto":
                    try:
                        ray.init(address="auto", log_to_driver=False)
                    except ConnectionError:
                        ray.init(include_dashboard=False, log_to_driver=False)
                        self.started = True
                else:
                    ray.init(address=address, log_to_driver=False)
            except Exception as e:
                raise ClusterError(f"--cluster {address}: {e}") from None
        if count <= 0:
            count = max(1, int(ray.cluster_resources().get("CPU", 1)))
        self.count = count
        seed = os.environ.get("PYTHONHASHSEED") or CLUSTER_SEED
        actor = ray.remote(num_cpus=1, runtime_env={"env_vars": {"PYTHONHASHSEED": seed}})(
            PartitionWorker
        )
        self.actors: list[Any] = [
            actor.remote(i, count, factory, invariant, deadlock) for i in range(count)
        ]

    def call(self, method: str, args: Sequence[tuple[Any, ...]]) -> list[Any]:
        refs = [getattr(a, method).remote(*arg) for a, arg in zip(self.actors, args, strict=True)]
        try:
            return list(ray.get(refs))
        except ray.exceptions.RayError as e:
            raise ClusterError(f"a cluster worker failed: {e}") from None

    def call_one(self, method: str, args: tuple[Any, ...]) -> Any:
        return ray.get(getattr(self.actors[0], method).remote(*args))

    def close(self) -> None:
        for a in self.actors:
            ray.kill(a)
        self.actors = []
        if self.started:
            ray.shutdown()
