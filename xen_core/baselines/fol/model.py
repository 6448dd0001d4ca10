r"""FOL network (Yao et al. 2019): a :class:`~xen_core.experts.behavior.model.BehaviorModel` with ``score = "unscaled"``.

FOL is a recurrent encoder-decoder over an object's past boxes and RoIAlign flow features that
predicts its next :math:`\delta = 10` boxes; the anomaly score is the prediction-consistency STD
eq. (fol-anomaly-score), *unscaled* (no division by the box height, unlike Xen's behavior expert).
The behavior expert (Sec. 4.3: box and flow GRU encoders, AvgPool fusion, autoregressive decoder from
the anchor box) is FOL-style by design, so FOL reuses its network with ``inputs = ("box", "flow")``
or ``("box",)`` (no image pipeline).

Deviations from the original FOL, named in ``docs/baselines.md``: no ego-motion encoder / predictor
(odometry is not in the data): 3.21M parameters and 10.5M MACs per object-step at the paper sizes vs
Table 7's 5.2M / 32.8M, which include the ego-motion branch; DIS flow instead of FlowNet2; the shipped
``edge`` profile halves the GRU / FC widths (512 -> 256) so the checkpoint is < 10 MB.
"""
from __future__ import annotations

from typing import Mapping, Sequence

from xen_core.errors import XenError
from xen_core.experts.behavior.model import BehaviorConfig, BehaviorModel, macs_by_part, parse_inputs

#: Table 7.
PAPER_PARAMS = 5.2e6
PAPER_FLOPS = 32.8e6

PROFILES = {
    "paper": dict(hidden=512, box_fc=(512, 64), flow_fc=(512, 64), fusion_fc=(512, 512)),
    "edge": dict(hidden=256, box_fc=(256, 64), flow_fc=(256, 64), fusion_fc=(256, 256)),
}


def fol_config(profile: str = "edge", inputs: str | Sequence[str] = ("box", "flow")) -> BehaviorConfig:
    """The behavior-model config of FOL: ``delta = 10``, unscaled score, no image pipeline."""
    if profile not in PROFILES:
        raise XenError(f"unknown fol profile {profile!r}; expected one of {','.join(PROFILES)}")
    inp = parse_inputs(inputs)
    if "image" in inp:
        raise XenError("FOL has no image input (its inputs are box or box,flow)")
    return BehaviorConfig(inputs=inp, score="unscaled", **PROFILES[profile])


def model_from_config(config: Mapping, state_dict: Mapping | None = None, where: str = "checkpoint") -> BehaviorModel:
    """Rebuild the FOL network (a behavior model) from its config and, when given, its weights."""
    try:
        model = BehaviorModel(BehaviorConfig.from_dict(dict(config)))
        if state_dict is not None:
            model.load_state_dict(dict(state_dict))
    except (TypeError, RuntimeError, KeyError) as e:
        raise XenError(f"{where}: weights do not fit the FOL model ({str(e).splitlines()[0][:200]})") from None
    if model.config.score != "unscaled":
        raise XenError(f"{where}: a FOL config must have score 'unscaled', got {model.config.score!r}")
    return model.eval()


def describe_profile(profile: str, inputs: Sequence[str] = ("box", "flow")) -> dict:
    """Params and MACs per object-step (behavior expert's convention, which reproduces Table 7)."""
    cfg = fol_config(profile, inputs)
    params = sum(p.numel() for p in BehaviorModel(cfg).parameters())
    macs = sum(macs_by_part(cfg).values())
    return {"model": "fol", "profile": profile, "params": int(params), "flops": float(macs),
            "paper_params": PAPER_PARAMS, "paper_flops": PAPER_FLOPS,
            "note": (f"behavior model, inputs {'+'.join(cfg.inputs)}, hidden {cfg.hidden}, unscaled STD score; "
                     f"flops = MACs per tracked object and step. No ego-motion branch (Table 7's FOL has one).")}
