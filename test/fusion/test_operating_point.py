"""The fused alarm's operating point: a threshold fitted on the fused score, applied only where it belongs."""
import numpy as np
import pytest

from xen_core.errors import XenError
from xen_core.fusion.kalman import XenFusion, fit_fused_threshold, fuse_clip
from xen_core.fusion.operating_point import OperatingPoint, normalization_of
from xen_core.scores.calibration import Calibration, ExpertCalibration
from xen_core.scores.io import ClipScores


def cal(mean=0.0):
    return Calibration({e: ExpertCalibration(mean, 1.0, 1.645, "real") for e in ("ffp", "str")})


def test_fused_threshold_is_the_quantile_of_the_fused_score(rng):
    c = cal()
    clips = {f"c{i}": ClipScores(np.arange(200), {"ffp": rng.normal(size=200), "str": rng.normal(size=200)})
             for i in range(3)}
    fusion = XenFusion(c, ("ffp", "str"), "immediate")
    tau = fit_fused_threshold(fusion, clips, 0.99)
    fused = np.concatenate([fuse_clip(fusion, s).columns["score"] for s in clips.values()])
    assert tau == pytest.approx(np.quantile(fused, 0.99))  # the empirical threshold method
    # the paper's rule is far out on the fused score: every expert at its own 95 % at once
    assert fusion.threshold == pytest.approx(1.645) and tau < fusion.threshold
    assert XenFusion(c, ("ffp", "str"), "immediate", tau).threshold == tau


def test_operating_point_applies_only_to_its_ensemble_start_and_calibration(tmp_path):
    op = OperatingPoint(0.99, "immediate", {"ffp,str": 0.5}, normalization_of(cal(), ("ffp", "str")))
    op.save(tmp_path / "op.json")
    op = OperatingPoint.load(tmp_path / "op.json")
    assert op.threshold_for(("ffp", "str"), "immediate", cal()) == (0.5, "")
    assert op.threshold_for(("ffp", "str", "int"), "immediate", cal())[0] is None
    assert "start mode" in op.threshold_for(("ffp", "str"), "all", cal())[1]
    assert "calibration of ffp" in op.threshold_for(("ffp", "str"), "immediate", cal(0.1))[1]
    (tmp_path / "bad.json").write_text("{")
    with pytest.raises(XenError, match="cannot read"):
        OperatingPoint.load(tmp_path / "bad.json")
    with pytest.raises(XenError, match="no such"):
        OperatingPoint.load(tmp_path / "missing.json")
