"""``xen run --profile`` (xen_ros/tools/profiles.py): deployment profiles merged over the params, and the
executor threads of edge2 checked by ``xen run``."""
from __future__ import annotations

import pytest
import yaml

from harness import REPO
from xen_core.errors import XenError


def test_edge2_profile_merges_over_the_params_and_keeps_the_users_env(tmp_path):
    from xen_ros.tools.profiles import PROFILES, apply_profile, get_profile

    params = tmp_path / "p.yaml"
    params.write_text("fusion:\n  ros__parameters:\n    max_wait: 0.7\n    period_wait: 0.0\n"
                      "scene_expert:\n  ros__parameters:\n    threads: 2\n    checkpoint: my.pt\n")
    env = {"OMP_NUM_THREADS": "4"}
    out = apply_profile(params, "edge2", env)
    cfg = yaml.safe_load(out.read_text())
    assert cfg["fusion"]["ros__parameters"] == {"max_wait": 0.7, "period_wait": 1.0}
    assert cfg["scene_expert"]["ros__parameters"] == {"threads": 1, "checkpoint": "my.pt", "runtime": "auto"}
    assert cfg["behavior_expert"]["ros__parameters"]["threads"] == 1 and cfg["tracker"]["ros__parameters"]["threads"] == 1
    assert env["OMP_NUM_THREADS"] == "4" and env["OMP_WAIT_POLICY"] == "PASSIVE"  # the user's value wins
    assert params.read_text().count("period_wait: 0.0") == 1  # the user's file is not changed
    # every parameter a profile sets is declared by the node (no typo silently ignored)
    shipped = yaml.safe_load((REPO / "config" / "xen.yaml").read_text())
    for prof in PROFILES.values():
        for node, values in prof.params.items():
            if node in shipped:
                known = set(shipped[node]["ros__parameters"])
                assert set(values) <= known, (prof.name, node, set(values) - known)
    with pytest.raises(XenError, match="unknown profile 'edge9'.*edge2"):
        get_profile("edge9")


def test_edge2_sets_two_executor_threads_and_xen_run_checks_the_option():
    import argparse

    from xen_ros.commands.run import check_options
    from xen_ros.tools.profiles import get_profile

    assert get_profile("edge2").executor_threads == 2
    assert get_profile("edge2").threads_for(tracker=False) == 2 and get_profile("edge2").threads_for(tracker=True) == 3

    def ns(**kw):
        base = dict(single_process=True, no_restart=False, executor_threads=None, restart_delay=1.0,
                    max_restarts=5, max_backoff=60.0, healthy_after=30.0, shutdown_timeout=20.0)
        return argparse.Namespace(**{**base, **kw})

    check_options(ns(executor_threads=2))
    with pytest.raises(XenError, match="--executor-threads: only with --single-process"):
        check_options(ns(single_process=False, executor_threads=2))
    with pytest.raises(XenError, match=r"--executor-threads must be 1\.\.16, got 0"):
        check_options(ns(executor_threads=0))
