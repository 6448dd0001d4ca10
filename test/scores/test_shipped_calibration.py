"""Every shipped checkpoint's thresholds mean what they say on its own calibration data.

For each checkpoint in ``xen_core/weights`` (scene, interaction, behavior, and the four baselines):

* the raw scores its calibration was fitted on are stored in ``meta["calibration_scores"]``
  (``scripts/recalibrate_shipped.py``), with the data they come from in ``meta["calibration_data"]``;
* a prefix of the first calibration clip is **re-scored** with the checkpoint's streaming scorer and must equal
  the stored scores (the scorers are causal, so a prefix scores as the start of the whole clip): the stored
  scores are the checkpoint's real scores on that data. Subsampled (the first 2.5 s of one clip) to keep the
  test to a few minutes on one thread; set ``XEN_FULL_CALIBRATION_CHECK=1`` to re-score all of it instead;
* the fraction of calibration frames above each threshold is 1 - alpha +- 1 percentage point, and re-fitting
  the stored scores with the current method gives the stored calibration.
"""
from __future__ import annotations

import os

import numpy as np
import pytest

from xen_core.checkpoint import WEIGHTS_DIR, load_checkpoint
from xen_core.experts import REGISTRY
from xen_core.eval.recalibrate import calibration_data, recalibrate_checkpoint, score_calibration_data
from xen_core.scores.calibration import fraction_above
from xen_core.scores.io import scores_from_meta

FULL = os.environ.get("XEN_FULL_CALIBRATION_CHECK") == "1"
PREFIX_S = 2.5
SHIPPED = [n for n, s in REGISTRY.items() if (WEIGHTS_DIR / s.checkpoint).is_file()]


@pytest.fixture(scope="module", autouse=True)
def one_thread():
    import torch

    n = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(n)


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_threshold_fraction(name, shared_data):
    ck = load_checkpoint(WEIGHTS_DIR / REGISTRY[name].checkpoint, name)
    assert "calibration_scores" in ck.meta, f"{name}: run scripts/recalibrate_shipped.py"
    data = calibration_data(ck)
    assert not any("dad" in str(e.get("frames", "")) + str(e.get("tracks", "")) for e in data)
    stored = scores_from_meta(ck.meta["calibration_scores"])
    if FULL:
        fresh = score_calibration_data(ck, data, progress=False)
        assert set(fresh) == set(stored)
    else:
        fresh = score_calibration_data(ck, data[:1], progress=False, max_seconds=PREFIX_S)
    for clip, got in fresh.items():
        ref = stored[clip]
        n = len(got)
        assert n >= 10 and np.array_equal(got.frames, ref.frames[:n]), clip
        for col in REGISTRY[name].columns:
            np.testing.assert_allclose(got.columns[col], ref.columns[col][:n], rtol=1e-4, atol=1e-6,
                                       err_msg=f"{name} {clip} {col}")
    scores = fresh if FULL else stored
    for col, f in fraction_above(scores, ck.calibration).items():
        target = 1 - ck.calibration[col].alpha
        assert abs(f - target) <= 0.01, f"{name}/{col}: {100 * f:.2f} % of calibration frames above tau"
    refit = recalibrate_checkpoint(ck, stored)
    for col, ec in refit.experts.items():
        assert ec.threshold == pytest.approx(ck.calibration[col].threshold)
        assert ec.mean == pytest.approx(ck.calibration[col].mean)
        assert ec.std == pytest.approx(ck.calibration[col].std)


def test_calibration_data_is_the_checkpoints_own():
    """The data a checkpoint is recalibrated on is its own meta["calibration_data"]: there is no per-expert
    fallback, a checkpoint without it is refused in one line, and no entry may point into dad/."""
    from xen_core.checkpoint import Checkpoint
    from xen_core.errors import XenError

    entry = {"tracks": "kitti_tracking/label_02/0000.txt", "tracks_format": "kitti"}
    assert calibration_data(Checkpoint("interaction", {}, {}, meta={"calibration_data": [entry]})) == [entry]
    with pytest.raises(XenError, match="no calibration_data in the checkpoint meta"):
        calibration_data(Checkpoint("interaction", {}, {}, meta={}))
    with pytest.raises(XenError, match="DAD clip"):
        calibration_data(Checkpoint("scene", {}, {}, meta={"calibration_data": [{"frames": "dad/000478"}]}))
    with pytest.raises(XenError, match="needs 'frames' or 'tracks'"):
        calibration_data(Checkpoint("scene", {}, {}, meta={"calibration_data": [{"fps": 10.0}]}))


@pytest.mark.parametrize("name", SHIPPED)
def test_every_shipped_checkpoint_records_its_calibration_data(name):
    """What replaced the hand-keyed fallback list: each shipped checkpoint names its calibration data."""
    ck = load_checkpoint(WEIGHTS_DIR / REGISTRY[name].checkpoint, name)
    assert calibration_data(ck), name
