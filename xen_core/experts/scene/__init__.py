"""The scene expert (Sec. 4.1): future frame prediction (FFP) and spatio-temporal reconstruction (STR).

``SceneScorer`` is the streaming scorer that ``xen score scene`` and the ROS
node share; ``describe()`` reports each profile's size for ``xen info``.
"""
from __future__ import annotations

from xen_core.experts.scene.model import PROFILES, SCENE_SIZE, T_FFP, SceneNets, SceneProfile, complexity, get_profile
from xen_core.experts.scene.scorer import SceneScorer

#: Table 7 of the paper: the scene expert (FFP + STR, with OFP).
PAPER_PARAMS = 8.1e6
PAPER_FLOPS = 57.9e9

__all__ = ["PROFILES", "SCENE_SIZE", "T_FFP", "SceneNets", "SceneProfile", "SceneScorer", "complexity",
           "describe", "get_profile"]


def describe() -> list[dict]:
    """One dict per profile: ``model, profile, params, flops, paper_params, paper_flops, note``.

    ``flops`` is the MAC count of :func:`xen_core.complexity.count_macs` in its default ``"output"``
    convention (Table 7's and thop's: it reproduces AnoPred's 7.7M / 42.2G row), at 256x256,
    batch 1, excluding the flow and disparity providers as Table 7 does. It is *not* MACs x 2;
    the note gives the ``"input"`` count too (the true arithmetic: ``"output"`` counts the
    OFP's transposed convolutions 4x).
    """
    out = []
    for name, prof in PROFILES.items():
        c = complexity(prof)["scene"]
        out.append({
            "model": "scene",
            "profile": name,
            "params": int(c["params"]),
            "flops": int(c["macs"]),
            "paper_params": int(PAPER_PARAMS),
            "paper_flops": int(PAPER_FLOPS),
            "note": (f"OFP+FFP+STR at {SCENE_SIZE[0]}x{SCENE_SIZE[1]}, widths OFP {list(prof.ofp_widths)}, "
                     f"FFP {prof.ffp_width}, STR {list(prof.str_widths)}; flops = MACs per frame, convention "
                     f"'output' (ConvTranspose2d per output position: Table 7's, as thop; not x2); convention "
                     f"'input' {c['macs_input'] / 1e9:.2f}G; flow and disparity providers excluded, as in Table 7"),
        })
    return out
