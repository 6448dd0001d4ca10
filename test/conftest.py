"""Shared pytest fixtures and the ROS networking rule for every test run."""
from __future__ import annotations

import os
import tempfile
from pathlib import Path

import pytest

# Networking rule: DDS must never multicast off this machine, and each run gets its own domain.
os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
os.environ.setdefault("ROS_DOMAIN_ID", str(1 + os.getpid() % 100))
os.environ.setdefault("ROS_LOG_DIR", tempfile.mkdtemp(prefix="xen-roslog-"))

REPO = Path(__file__).resolve().parents[1]
SHARED_DATA = Path(os.environ.get("XEN_SHARED_DATA", REPO.parent / "shared" / "data"))


@pytest.fixture(scope="session")
def shared_data() -> Path:
    """``../shared/data``; the test is skipped when it is absent."""
    if not SHARED_DATA.is_dir():
        pytest.skip(f"shared data not found at {SHARED_DATA} (set XEN_SHARED_DATA)")
    return SHARED_DATA


@pytest.fixture()
def rng():
    import numpy as np

    return np.random.default_rng(0)
