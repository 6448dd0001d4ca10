"""Deployment profiles of ``xen run --profile NAME``: thread budgets and fusion timing for a target machine.

A profile is an environment (thread pools of the native libraries, set before any node imports them) plus
parameter overrides merged over the params file (:func:`apply_profile` writes the merged file). It changes no
score: the schedule of the experts (``period``) is the registry's, so a profile's live scores equal the offline
ones. ``docs/ros.md`` ("Profiles") says what each value is for and how it was measured.

``edge2``: the 2-core CPU target, every node of the graph (three experts, the fusion and the tracker) on two
cores. One intra-op thread per node (``threads: 1``: torch, OpenVINO / ONNX Runtime and OpenCV; the scene's
compiled runtime runs its pool with spinning off), the OpenMP / BLAS pools of the native libraries at one
thread that sleeps when idle (``OMP_WAIT_POLICY=PASSIVE``, ``KMP_BLOCKTIME=0``: a waiting node must not
burn the core of a computing one), and a fusion that waits for an expert at most its declared period
(``period_wait: 1``), so the fused stream keeps the model rate with bounded latency. With ``xen run
--single-process`` it runs the nodes on 2 executor threads (``executor_threads``), one callback per node at a
time: two nodes compute at once, each on its one intra-op thread, which is the two cores. With ``--tracker``, 3
(``executor_threads_tracker``): one per node that computes for tens of milliseconds a frame (the scene expert, the
tracker) and one for the light ones (the box experts, the fusion), which otherwise wait for a heavy node to free
a thread (measured: ``docs/runtime.md``, "three executor threads with the tracker").
"""
from __future__ import annotations

import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, MutableMapping

from xen_core.errors import XenError

#: Most executor threads of ``xen run --single-process`` (:mod:`xen_ros.tools.single_process`).
MAX_EXECUTOR_THREADS = 16


@dataclass(frozen=True)
class Profile:
    """One deployment profile.

    Attributes:
        name: ``--profile`` value.
        description: One line for ``--help`` and the bench rows.
        env: Environment variables of every node (the user's own values win).
        params: ``{node: {parameter: value}}`` merged over the params file.
        executor_threads: Callbacks running at once in ``xen run --single-process`` (one per node at most);
            ``--executor-threads`` overrides it.
        executor_threads_tracker: The same with ``--tracker`` (None: ``executor_threads``).
    """

    name: str
    description: str
    env: dict[str, str] = field(default_factory=dict)
    params: dict[str, dict[str, Any]] = field(default_factory=dict)
    executor_threads: int = 1
    executor_threads_tracker: int | None = None

    def threads_for(self, tracker: bool) -> int:
        """The executor threads of a single-process graph with or without the tracker node."""
        return self.executor_threads_tracker if tracker and self.executor_threads_tracker else self.executor_threads


_ONE_THREAD = {"OMP_NUM_THREADS": "1", "OMP_WAIT_POLICY": "PASSIVE", "KMP_BLOCKTIME": "0", "MKL_NUM_THREADS": "1",
               "OPENBLAS_NUM_THREADS": "1", "OPENCV_FOR_THREADS_NUM": "1"}

PROFILES: dict[str, Profile] = {p.name: p for p in (
    Profile("edge2", "2-core CPU: one sleeping intra-op thread per node, fusion waits at most an expert's period, "
                     "single process on 2 executor threads (3 with the tracker)",
            dict(_ONE_THREAD),
            {"scene_expert": {"threads": 1, "runtime": "auto"}, "interaction_expert": {"threads": 1},
             "behavior_expert": {"threads": 1}, "tracker": {"threads": 1, "runtime": "auto"}, "fusion": {"period_wait": 1.0}},
            executor_threads=2, executor_threads_tracker=3),
)}


def get_profile(name: str) -> Profile:
    """The profile ``name``; a clear error listing the known ones otherwise."""
    try:
        return PROFILES[name]
    except KeyError:
        raise XenError(f"unknown profile {name!r} (known: {', '.join(PROFILES)})") from None


def merged_params(params: str | Path, profile: Profile) -> dict[str, Any]:
    """The params file with the profile's parameters merged over it (node by node)."""
    import yaml

    try:
        cfg = yaml.safe_load(Path(params).read_text()) or {}
    except (OSError, yaml.YAMLError) as e:
        raise XenError(f"{params}: cannot read the params file: {e}") from None
    if not isinstance(cfg, dict):
        raise XenError(f"{params}: not a ROS 2 params file (a mapping of node names)")
    for node, values in profile.params.items():
        entry = cfg.setdefault(node, {})
        entry.setdefault("ros__parameters", {}).update(values)
    return cfg


def apply_profile(params: str | Path, name: str, env: MutableMapping[str, str]) -> Path:
    """Apply the profile ``name``: set its environment in ``env`` (keeping values already there) and return a
    params file with its parameters merged over ``params`` (a new temporary file)."""
    import yaml

    prof = get_profile(name)
    for k, v in prof.env.items():
        env.setdefault(k, v)
    cfg = merged_params(params, prof)
    out = Path(tempfile.mkdtemp(prefix=f"xen-profile-{prof.name}-")) / "params.yaml"
    out.write_text(f"# {Path(params)} with the xen run profile {prof.name}: {prof.description}\n"
                   + yaml.safe_dump(cfg, sort_keys=False))
    return out
