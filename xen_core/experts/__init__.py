"""The one registry of experts (and baselines): what each scores, from what, with which class and weights.

Every place that needs to know the pipeline reads :data:`REGISTRY`: the launcher and the launch file (which
nodes to start), the generic expert node (which inputs to subscribe, which scorer to build), the fusion node
(which score columns come from which topic), ``xen evaluate`` / ``xen score`` / ``xen calibrate`` and the bench.
Adding an expert means adding one :class:`ExpertSpec` here plus its package under ``xen_core/experts/``.

Scorer classes are named by ``"module:Class"`` strings and imported on first use (:meth:`ExpertSpec.scorer_class`),
so that reading the registry never imports torch.
"""
from __future__ import annotations

import importlib
from dataclasses import dataclass
from typing import Any

from xen_core.errors import XenError

#: Inputs a scorer can take from a :class:`xen_core.inputs.frame.Frame`.
INPUTS = ("image", "boxes")


@dataclass(frozen=True)
class ExpertSpec:
    """One entry of the registry.

    Attributes:
        name: Expert name (``scene``); its node is ``<name>_expert``, its topics ``xen/<name>/...``.
        columns: Score columns it produces, in the scores CSV and the fusion state (``ffp``, ``str``).
        inputs: What it reads from a frame (``image``, ``boxes``).
        scorer: ``"module:Class"`` of its streaming scorer (``from_checkpoint``, ``reset``, ``update(frame)``).
        checkpoint: File name of its shipped default checkpoint in ``xen_core/weights/``.
        fused: True for the ensemble's experts (Sec. 5), False for the baselines (Table 2), which are
            calibrated and scored the same way but never fused.
        reference: A trivial reference of the evaluation report (``xen_core.eval.events``): no weights, no
            calibration, never fused, not a baseline; ``xen evaluate`` scores it beside every method.
        lowpass: Columns that go through the causal Butterworth low-pass before normalisation (Sec. 4.2, 4.3).
        period: The rate the expert sustains, in model-rate frames per scored frame: 1 scores every frame
            (:data:`xen_core.MODEL_RATE_HZ`), ``k`` every k-th one (:class:`xen_core.experts.offline.ScoreSchedule`:
            frames 0, k, 2k, ... after a reset). The scorer still sees every frame (``update(frame, score=False)``
            in between when it has that hook), so its causal state is that of every frame. Its scores stay
            fresh for ``period`` frames (:mod:`xen_core.fusion.freshness`); the fusion skips the expert's
            Kalman update on the frames without a score. The same schedule runs live (the expert node) and
            offline (:func:`xen_core.experts.offline.score_frames`), so live equals offline frame by frame.
    """

    name: str
    columns: tuple[str, ...]
    inputs: tuple[str, ...]
    scorer: str
    checkpoint: str
    fused: bool = True
    lowpass: tuple[str, ...] = ()
    reference: bool = False
    period: int = 1

    def __post_init__(self) -> None:
        if not isinstance(self.period, int) or isinstance(self.period, bool) or self.period < 1:
            raise XenError(f"expert {self.name}: period must be an integer >= 1, got {self.period!r}")

    def fresh_s(self, model_rate_hz: float) -> float:
        """Seconds a score of this expert stays fresh: ``period`` model-rate frames."""
        return self.period / model_rate_hz if model_rate_hz > 0 else 0.0

    @property
    def node(self) -> str:
        """The ROS node name of this expert."""
        return f"{self.name}_expert"

    @property
    def scores_topic(self) -> str:
        """Relative topic of its per-frame scores."""
        return f"xen/{self.name}/scores"

    @property
    def calibration_topic(self) -> str:
        """Relative, latched (transient-local) topic of its calibration (JSON)."""
        return f"xen/{self.name}/calibration"

    def scorer_class(self) -> Any:
        """Import and return the scorer class."""
        mod, _, cls = self.scorer.partition(":")
        try:
            return getattr(importlib.import_module(mod), cls)
        except (ImportError, AttributeError) as e:
            raise XenError(f"expert {self.name}: cannot load scorer {self.scorer!r}: {e}") from None

    def build(self, checkpoint: str | None = None, scorer_class: str = "", **options: Any) -> Any:
        """The scorer from ``checkpoint`` (None: the shipped default); ``scorer_class`` (``module:Class``)
        replaces the entry's class (tests); ``options`` that its ``from_checkpoint`` accepts are passed on
        (``threads``, ``runtime``), the others ignored."""
        import inspect

        cls = ExpertSpec(self.name, self.columns, self.inputs, scorer_class, "").scorer_class() if scorer_class \
            else self.scorer_class()
        accepted = inspect.signature(cls.from_checkpoint).parameters
        return cls.from_checkpoint(checkpoint or None, **{k: v for k, v in options.items() if k in accepted})


#: Every entry scores every model-rate frame (``period=1``): measured on the quiet 2-core target, the scene
#: expert's ``update`` p50 is ~100 ms (issue 18), so a live 10 Hz graph there needs ``period=2`` for it until
#: its own speed-up lands; changing a period changes ``xen evaluate``'s numbers too (same schedule offline).
REGISTRY: dict[str, ExpertSpec] = {
    s.name: s
    for s in (
        ExpertSpec("scene", ("ffp", "str"), ("image",), "xen_core.experts.scene.scorer:SceneScorer", "scene.pt"),
        ExpertSpec("interaction", ("int",), ("boxes",), "xen_core.experts.interaction.scorer:InteractionScorer",
                   "interaction.pt", lowpass=("int",)),
        ExpertSpec("behavior", ("beh",), ("image", "boxes"), "xen_core.experts.behavior.scorer:BehaviorScorer",
                   "behavior.pt", lowpass=("beh",)),
        ExpertSpec("conv_ae", ("conv_ae",), ("image",), "xen_core.baselines.conv_ae.scorer:ConvAEScorer", "conv_ae.pt",
                   fused=False),
        ExpertSpec("anopred", ("anopred",), ("image",), "xen_core.baselines.anopred.scorer:AnoPredScorer", "anopred.pt",
                   fused=False),
        ExpertSpec("fol", ("fol",), ("image", "boxes"), "xen_core.baselines.fol.scorer:FOLScorer", "fol.pt",
                   fused=False),
        ExpertSpec("fol_ensemble", ("fol_ensemble",), ("image", "boxes"),
                   "xen_core.baselines.fol_ensemble.scorer:FOLEnsembleScorer", "fol_ensemble.pt", fused=False),
        ExpertSpec("cv_box", ("cv_box",), ("boxes",), "xen_core.eval.events:ConstantVelocityScorer", "",
                   fused=False, reference=True),
    )
}


def fused_experts() -> list[ExpertSpec]:
    """The ensemble's experts, in the order of the Kalman state's columns (Sec. 5.2)."""
    return [s for s in REGISTRY.values() if s.fused]


def baselines() -> list[ExpertSpec]:
    """The paper's baselines (Table 2): calibrated and scored like the experts, never fused."""
    return [s for s in REGISTRY.values() if not s.fused and not s.reference]


def references() -> list[ExpertSpec]:
    """The trivial references scored beside every method in ``xen evaluate``."""
    return [s for s in REGISTRY.values() if s.reference]


def get(name: str) -> ExpertSpec:
    """The registry entry ``name``; a clear error listing the known names otherwise."""
    try:
        return REGISTRY[name]
    except KeyError:
        raise XenError(f"unknown expert {name!r} (known: {', '.join(REGISTRY)})") from None


def expert_of_column(column: str) -> ExpertSpec:
    """The registry entry that produces score column ``column``."""
    for s in REGISTRY.values():
        if column in s.columns:
            return s
    raise XenError(f"no expert produces score column {column!r}")


def parse_expert_names(text: str | None, fused_only: bool = True) -> list[ExpertSpec]:
    """``"scene,interaction"`` (or empty for all fused experts) to registry entries."""
    if not text:
        return fused_experts()
    out = [get(n.strip()) for n in text.split(",") if n.strip()]
    if fused_only:
        bad = [s.name for s in out if not s.fused]
        if bad:
            raise XenError(f"not an ensemble expert: {', '.join(bad)}")
    return out
