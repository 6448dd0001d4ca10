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
from types import MappingProxyType
from typing import Any, Mapping

from xen_core import SUPPORTS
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
        cue: A label-free physical cue (``xen_core.experts.cues``): weight-free, calibrated and scored like a
            baseline, not fused until it beats the references on the camera benchmark.
        lowpass: Columns that go through the causal Butterworth low-pass before normalisation (Sec. 4.2, 4.3).
        novelty: Columns normalised as their temporal novelty, the score minus the median of its own recent
            past (:mod:`xen_core.scores.novelty`; a deviation, measured on the camera benchmark).
        alarm: Whether its columns are in the shipped alarm: fused by default (``xen run``, the fusion node's
            ``experts``). An expert left out still runs and publishes its scores; ``--fusion-experts`` fuses it.
        support: KDE support of each column, in the order of ``columns`` (one of :data:`SUPPORTS`).
        colours: Matplotlib colour of each column in the plots (``xen evaluate --plot``, ``xen demo``).
        cli: Module of its command-line hooks (``xen_core.cli.<module>``), each optional:
            ``add_train(subparsers)`` registers its ``xen train`` sub-command(s) (a module shared by
            several entries is called once), ``score_options(parser, spec)`` adds the flags of its own to
            the generic ``xen score <cli_name>`` (:mod:`xen_core.cli.score`), ``score_kwargs(args)`` maps
            them to ``from_checkpoint`` keywords and ``check_score(args, spec)`` rejects bad combinations.
        about: One sentence on what its score is, for ``xen score <cli_name> --help``.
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
    novelty: tuple[str, ...] = ()
    alarm: bool = True
    reference: bool = False
    cue: bool = False
    period: int = 1
    support: tuple[str, ...] = ()
    colours: tuple[str, ...] = ()
    cli: str = ""
    about: str = ""

    def __post_init__(self) -> None:
        if not isinstance(self.period, int) or isinstance(self.period, bool) or self.period < 1:
            raise XenError(f"expert {self.name}: period must be an integer >= 1, got {self.period!r}")
        for field, values in (("low-pass", self.lowpass), ("novelty", self.novelty)):
            bad = [c for c in values if c not in self.columns]
            if bad:
                raise XenError(f"expert {self.name}: {field} columns {bad} are not among its columns {self.columns}")
        for field, values in (("support", self.support), ("colours", self.colours)):
            if values and len(values) != len(self.columns):
                raise XenError(f"expert {self.name}: one {field} entry per column {self.columns}, got {values}")
        if any(v not in SUPPORTS for v in self.support):
            raise XenError(f"expert {self.name}: support must be among {', '.join(SUPPORTS)}, got {self.support}")

    @property
    def cli_name(self) -> str:
        """Its sub-command name in ``xen score`` / ``xen train`` (``conv_ae`` -> ``conv-ae``)."""
        return self.name.replace("_", "-")

    def cli_hook(self, hook: str) -> Any:
        """The function ``hook`` of its :attr:`cli` module, or None (no module, or no such function)."""
        if not self.cli:
            return None
        return getattr(importlib.import_module(self.cli), hook, None)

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


#: Every entry scores every model-rate frame (``period=1``, the paper's schedule): measured on the quiet 2-core
#: target, the shipped scene expert's ``update`` p50 is ~40 ms (``docs/runtime.md``), within a 10 Hz frame; a
#: period above 1 changes ``xen evaluate``'s numbers too (same schedule offline; ``docs/ros.md``).
#: KDE supports: ffp and AnoPred are -PSNR (real); str, Conv-AE's MSE, FOL's STD and the FOL-Ensemble map mean are
#: positive; int / beh are normalised as their novelty, a difference (real); the looming rate is nonnegative.
REGISTRY: dict[str, ExpertSpec] = {
    s.name: s
    for s in (
        ExpertSpec("scene", ("ffp", "str"), ("image",), "xen_core.experts.scene.scorer:SceneScorer", "scene.pt",
                   alarm=False, support=("real", "positive"), colours=("tab:blue", "tab:cyan"), cli="xen_core.cli.scene",
                   about="ffp (-PSNR of the predicted frame, eq. ffp-score) and str (the scene-reconstruction "
                         "error); str starts at the 4th frame at the model rate (T_ffp), ffp at the 5th."),
        ExpertSpec("interaction", ("int",), ("boxes",), "xen_core.experts.interaction.scorer:InteractionScorer",
                   "interaction.pt", lowpass=("int",), novelty=("int",), support=("real",), colours=("tab:orange",),
                   cli="xen_core.cli.interaction",
                   about="the raw (unfiltered) s_int of the GRU-AE over object pairs (Sec. 4.2); frames before "
                         "the first full T_int window are empty cells."),
        ExpertSpec("behavior", ("beh",), ("image", "boxes"), "xen_core.experts.behavior.scorer:BehaviorScorer",
                   "behavior.pt", lowpass=("beh",), novelty=("beh",), support=("real",), colours=("tab:green",),
                   cli="xen_core.cli.behavior",
                   about="the raw (unfiltered) s_beh of the future-object-localisation network (Sec. 4.3); the "
                         "first two frames of a clip are empty cells."),
        ExpertSpec("conv_ae", ("conv_ae",), ("image",), "xen_core.baselines.conv_ae.scorer:ConvAEScorer", "conv_ae.pt",
                   fused=False, support=("positive",), colours=("tab:purple",), cli="xen_core.cli.baselines",
                   about="Conv-AE: the pixel MSE of the reconstruction of frame t from the stack of frames t-9..t "
                         "(empty for the first 9 frames at the model rate)."),
        ExpertSpec("anopred", ("anopred",), ("image",), "xen_core.baselines.anopred.scorer:AnoPredScorer", "anopred.pt",
                   fused=False, support=("real",), colours=("tab:brown",), cli="xen_core.cli.baselines",
                   about="AnoPred: -PSNR of the frame predicted from the 4 previous ones (empty for the first 4 "
                         "frames)."),
        ExpertSpec("fol", ("fol",), ("image", "boxes"), "xen_core.baselines.fol.scorer:FOLScorer", "fol.pt",
                   fused=False, support=("positive",), colours=("tab:pink",), cli="xen_core.cli.baselines",
                   about="FOL: the unscaled prediction-consistency STD over the tracked objects (eq. "
                         "fol-anomaly-score; 0 without objects, empty for the first 2 frames). Needs --tracks."),
        ExpertSpec("fol_ensemble", ("fol_ensemble",), ("image", "boxes"),
                   "xen_core.baselines.fol_ensemble.scorer:FOLEnsembleScorer", "fol_ensemble.pt", fused=False,
                   support=("positive",), colours=("tab:olive",), cli="xen_core.cli.baselines",
                   about="FOL-Ensemble: the mean of AnoPred's error map averaged with a Gaussian map of FOL's "
                         "object scores (empty for the first 4 frames). Give --tracks (without, no object is "
                         "scored)."),
        ExpertSpec("looming", ("loom",), ("boxes",), "xen_core.experts.cues.looming:LoomingScorer", "looming.pt",
                   fused=False, cue=True, support=("nonnegative",), colours=("tab:red",),
                   about="looming: 1/TTC (s^-1), the largest scale rate of the tracked boxes ahead (weight-free; "
                         "0 without a box ahead)."),
        ExpertSpec("egomotion", ("jolt",), ("image",), "xen_core.experts.cues.egomotion:EgoMotionScorer",
                   "egomotion.pt", fused=False, cue=True, support=("positive",), colours=("tab:gray",),
                   about="ego motion: the jolt of the camera's global motion (similarity fit to the DIS flow), "
                         "from the 3rd frame (weight-free)."),
        ExpertSpec("cv_box", ("cv_box",), ("boxes",), "xen_core.eval.events:ConstantVelocityScorer", "",
                   fused=False, reference=True, colours=("tab:gray",),
                   about="the constant-velocity box reference of the evaluation report (no weights, no "
                         "calibration)."),
    )
}


def fused_experts() -> list[ExpertSpec]:
    """The ensemble's experts, in the order of the Kalman state's columns (Sec. 5.2)."""
    return [s for s in REGISTRY.values() if s.fused]


def baselines() -> list[ExpertSpec]:
    """The paper's baselines (Table 2): calibrated and scored like the experts, never fused."""
    return [s for s in REGISTRY.values() if not s.fused and not s.reference and not s.cue]


def cue_experts() -> list[ExpertSpec]:
    """The label-free cues (``xen_core.experts.cues``): calibrated and scored like the baselines, not fused."""
    return [s for s in REGISTRY.values() if s.cue]


def references() -> list[ExpertSpec]:
    """The trivial references scored beside every method in ``xen evaluate``."""
    return [s for s in REGISTRY.values() if s.reference]


#: The ensemble's experts by name, in registry (Kalman state) order: the default graph of ``xen run`` / ``xen demo``.
FUSED_EXPERTS: tuple[str, ...] = tuple(s.name for s in fused_experts())
#: The fused score columns, in the order of the Kalman state (Sec. 5.2): ``ffp, str, int, beh``.
FUSED_COLUMNS: tuple[str, ...] = tuple(c for s in fused_experts() for c in s.columns)
#: The baselines' score columns (Table 2), calibrated like the experts but never fused.
BASELINE_COLUMNS: tuple[str, ...] = tuple(c for s in baselines() for c in s.columns)
#: The label-free cues' score columns, calibrated like the baselines, not fused.
CUE_COLUMNS: tuple[str, ...] = tuple(c for s in cue_experts() for c in s.columns)
#: Every calibrated score column: the fused ones, the baselines', the cues'.
CALIBRATED_COLUMNS: tuple[str, ...] = FUSED_COLUMNS + BASELINE_COLUMNS + CUE_COLUMNS
#: Every score column of the registry (experts, baselines, references): what a calibration file may hold.
SCORE_COLUMNS: tuple[str, ...] = tuple(c for s in REGISTRY.values() for c in s.columns)
#: Columns that go through the causal Butterworth low-pass before normalisation (Sec. 4.2, 4.3).
LOWPASS_COLUMNS: tuple[str, ...] = tuple(c for s in REGISTRY.values() for c in s.lowpass)
#: Columns normalised as their temporal novelty (:mod:`xen_core.scores.novelty`), after any low-pass.
NOVELTY_COLUMNS: tuple[str, ...] = tuple(c for s in REGISTRY.values() for c in s.novelty)
#: The shipped alarm's columns, in Kalman order: the fused experts whose ``alarm`` is set (docs/evaluation.md:
#: each beats the constant-velocity reference on the camera benchmark; the scene expert does not).
ALARM_COLUMNS: tuple[str, ...] = tuple(c for s in fused_experts() if s.alarm for c in s.columns)


#: ``{column: KDE support}`` of every calibrated column (``xen calibrate --support`` overrides it), read-only.
DEFAULT_SUPPORT: Mapping[str, str] = MappingProxyType(
    {c: sup for s in REGISTRY.values() for c, sup in zip(s.columns, s.support)})


def alarm_columns(specs) -> tuple[str, ...]:
    """The columns the fusion fuses by default when ``specs`` run: those of the experts in the shipped alarm
    (``alarm``), or every column of ``specs`` when none of them is (the user asked for those experts alone)."""
    specs = list(specs)
    cols = tuple(c for s in specs if s.alarm for c in s.columns)
    return cols or tuple(c for s in specs for c in s.columns)


def colours() -> dict[str, str]:
    """``{column: matplotlib colour}`` of every column that has one."""
    return {c: col for s in REGISTRY.values() for c, col in zip(s.columns, s.colours)}


def get(name: str) -> ExpertSpec:
    """The registry entry ``name``; a clear error listing the known names otherwise."""
    try:
        return REGISTRY[name]
    except KeyError:
        raise XenError(f"unknown expert {name!r} (known: {', '.join(REGISTRY)})") from None


def by_cli_name(name: str) -> ExpertSpec:
    """The registry entry whose :attr:`ExpertSpec.cli_name` (or name) is ``name``."""
    for s in REGISTRY.values():
        if name in (s.cli_name, s.name):
            return s
    raise XenError(f"unknown expert {name!r} (known: {', '.join(s.cli_name for s in REGISTRY.values())})")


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
