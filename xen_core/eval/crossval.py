r"""Camera-grouped cross-validation of the alarm: how the detector does on the next camera.

A setting chosen on the clips that measure it measures how well it fits them. Here every clip carries its
camera (:mod:`xen_core.eval.camera_set`), and for each camera :math:`g` (a *fold*) everything fitted on
data is fitted on the clips of the other cameras only, then applied to the clips of :math:`g`:

* the KDE normalisation of every score column (Sec. 5.1, eq. score-normalization), on the normal clips;
* the low-pass cut-off of ``int`` / ``beh``: each candidate of ``cutoffs_hz`` is calibrated on the training
  normal clips and the one that detects most training crashes at the budget (ties: the higher training
  clip AUC, then the lower cut-off) is kept;
* every row's alarm threshold τ, set for a **false-alarm budget**: the lowest τ with at most
  :math:`\lfloor B \cdot h\rfloor` alarm onsets on the :math:`h` hours of training normal footage
  (:func:`budget_threshold`; with minutes of footage and B = 10 per hour that is "no false alarm on any
  training normal clip"). The same rule sets τ for the experts alone, the fused variants, the baselines and
  the references, so no row gets a friendlier operating point than another.

Each clip is scored once, by the fold that held its camera out. The pooled held-out score of a row is its
*margin* :math:`s_t - \tau_g` (alarm = margin > 0), so the detection curve moves every fold's τ by the same
amount; the clip AUC ranks the clips by the maximum of their score itself (normalised by their fold's
calibration) over their last second, which needs no threshold.

Intervals: a stratified bootstrap over clips (crash and normal clips resampled separately, ``n_boot``
times, the same draws for every row) gives 95 % intervals of the detection rate, the false alarms per
hour and the clip AUC, and of each row's clip-AUC difference to the references and to the headline row:
a difference whose interval holds 0 is *within noise*. Clips of one camera are not independent, so the
intervals are, if anything, too narrow.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable, Iterable, Mapping, Sequence

import numpy as np

from xen_core import MODEL_RATE_HZ
from xen_core.config import BUDGET_PER_HOUR, CUTOFFS_HZ
from xen_core.errors import XenError
from xen_core.eval.events import REFERENCES, alarm_onsets, clip_events, time_since_start
from xen_core.eval.metrics import roc_auc
from xen_core.scores.io import ClipLabels, ClipScores
from xen_core.scores.novelty import GAP_S, MIN_HISTORY_S, WINDOW_S


def _registry(name: str):
    import xen_core.experts as registry

    return tuple(getattr(registry, name))


def alarm_row_name() -> str:
    """The row of the shipped alarm (the registry's ``ALARM_COLUMNS``): ``Xen-IB*``."""
    from xen_core.experts import ALARM_COLUMNS, expert_of_column

    names = dict.fromkeys(expert_of_column(c).name for c in ALARM_COLUMNS)
    return "Xen-" + "".join(n[0].upper() for n in names) + "*"


@dataclass
class CVConfig:
    """What the cross-validation fits and how it measures.

    Attributes:
        cutoffs_hz: Candidate low-pass cut-offs (Hz), chosen per fold on the training folds.
        budget_per_hour: False-alarm budget that sets every row's τ on the training normal footage.
        lowpass_start: Low-pass initial state (``steady``: the shipped pipeline's).
        novelty: Columns normalised as their temporal novelty (:mod:`xen_core.scores.novelty`; default the
            registry's, as shipped).
        novelty_settings: Its ``(window_s, gap_s, min_history_s)``.
        select_on: The fused row whose training-fold detection picks the cut-off (default the shipped
            alarm's, :func:`alarm_row_name`).
        n_boot: Bootstrap resamples.
        seed: Bootstrap seed.
        clip_window_s: The clip score is the maximum over this last part of the clip.
    """

    cutoffs_hz: tuple[float, ...] = CUTOFFS_HZ
    budget_per_hour: float = BUDGET_PER_HOUR
    lowpass_start: str = "steady"
    novelty: tuple[str, ...] = field(default_factory=lambda: _registry("NOVELTY_COLUMNS"))
    novelty_settings: tuple[float, float, float] = (WINDOW_S, GAP_S, MIN_HISTORY_S)
    select_on: str = field(default_factory=lambda: alarm_row_name())
    n_boot: int = 2000
    seed: int = 0
    clip_window_s: float = 1.0


@dataclass
class Row:
    """A method of the benchmark: how to turn a clip's raw scores into its score, given a fold's calibration.

    Attributes:
        name: Row name (``ffp``, ``Xen-SIB*``, ``cv_box``).
        kind: ``reference``, ``expert``, ``baseline``, ``cue`` or ``fused``.
        columns: Raw columns it reads (a fused row: the columns it fuses).
    """

    name: str
    kind: str
    columns: tuple[str, ...]


@dataclass
class Fold:
    """One held-out camera: what was fitted without it."""

    camera: str
    test_clips: list[str]
    cutoff_hz: float
    thresholds: dict[str, float]
    selection: dict[float, tuple[int, float]] = field(default_factory=dict)


def budget_threshold(normal: Sequence[np.ndarray], hours: float, budget_per_hour: float) -> float:
    r"""The lowest τ with at most :math:`\lfloor B h \rfloor` alarm onsets (alarm = s > τ) on ``normal``.

    Every τ above it allows no more onsets either (the candidates are scanned from the top). With no
    onset allowed it is the maximum of the normal scores. NaN values never alarm.

    Args:
        normal: One score array per normal clip.
        hours: Their total duration in hours.
        budget_per_hour: B, onsets per hour.
    """
    allowed = int(math.floor(budget_per_hour * hours + 1e-9))
    clean = [np.where(np.isfinite(v), v, -np.inf) for v in map(np.asarray, normal) if len(v)]
    vals = np.unique(np.concatenate([v[np.isfinite(v)] for v in clean])) if clean else np.array([])
    if not len(vals):
        return float("inf")
    tau = float(vals[-1])
    for cand in vals[::-1][1:]:  # descending: stop at the first τ over budget
        if sum(alarm_onsets(v > cand) for v in clean) > allowed:
            break
        tau = float(cand)
    return tau


def default_rows(columns: Iterable[str]) -> list[Row]:
    """The references, each calibrated column alone (experts, then baselines and cues), every fused variant
    whose experts are all in ``columns`` (the paper's S, SI, SIB, and the box experts without the scene, IB),
    from the registry."""
    from xen_core.experts import BASELINE_COLUMNS, CUE_COLUMNS, FUSED_COLUMNS, fused_experts
    from xen_core.fusion.kalman import VARIANTS

    cols = set(columns)
    rows = [Row("time", "reference", ())]
    rows += [Row(r, "reference", (r,)) for r in REFERENCES if r in cols and r != "time"]
    rows += [Row(c, "expert", (c,)) for c in FUSED_COLUMNS if c in cols]
    rows += [Row(c, "baseline", (c,)) for c in BASELINE_COLUMNS if c in cols]
    rows += [Row(c, "cue", (c,)) for c in CUE_COLUMNS if c in cols]
    rows += [Row(f"Xen-{v}*", "fused", e) for v, e in VARIANTS.items() if set(e) <= cols]
    box = [s for s in fused_experts() if "boxes" in s.inputs]  # the fusion without the scene: Xen-IB
    ib = tuple(c for s in box for c in s.columns)
    if 1 < len(box) < len(fused_experts()) and set(ib) <= cols:
        rows.append(Row("Xen-" + "".join(s.name[0].upper() for s in box) + "*", "fused", ib))
    return rows


def row_scores(row: Row, clips: Mapping[str, ClipScores], cal, fps: Mapping[str, float]) -> dict[str, np.ndarray]:
    """``{clip: score array}`` of ``row`` under calibration ``cal`` (NaN where it has no score).

    References are raw; an expert or baseline is its normalised smoothed score (low-passed where the calibration
    says); a fused row is the Kalman fusion's final state :math:`s_t` (``immediate`` start, Sec. 5.2).
    """
    from xen_core.fusion.kalman import XenFusion, fuse_clip

    from xen_core.experts import LOWPASS_COLUMNS
    from xen_core.scores.normalizer import ScoreNormalizer

    if row.kind == "fused":
        fusion = XenFusion(cal, row.columns, "immediate")
        return {c: fuse_clip(fusion, s).columns["score"] for c, s in clips.items()}
    out = {}
    for c, s in clips.items():
        if row.name == "time":
            out[c] = time_since_start(s, fps.get(c, MODEL_RATE_HZ))
        elif row.kind == "reference":
            out[c] = np.asarray(s.columns[row.name], float)
        else:  # what the expert node publishes as its normalised score
            norm = ScoreNormalizer(row.columns[0], cal, LOWPASS_COLUMNS)
            z = [norm.update(float(x))[1] for x in s.columns[row.columns[0]]]
            out[c] = np.array([np.nan if v is None else v for v in z])
    return out


def _hours(clips: Iterable[str], raw: Mapping[str, ClipScores], fps: Mapping[str, float]) -> float:
    h = 0.0
    for c in clips:
        f = raw[c].frames
        h += float((f[-1] - f[0] + 1) / fps.get(c, MODEL_RATE_HZ)) / 3600.0 if len(f) else 0.0
    return h


def _calibrate(clips: Mapping[str, ClipScores], columns: Sequence[str], cutoff_hz: float, config: "CVConfig"):
    from xen_core.eval.recalibrate import calibrate_scores

    return calibrate_scores(dict(clips), columns=list(columns), cutoff_hz=cutoff_hz, start=config.lowpass_start,
                            novelty=config.novelty, novelty_settings=config.novelty_settings)


def _detected(scores: Mapping[str, np.ndarray], raw: Mapping[str, ClipScores], labels: Mapping[str, ClipLabels],
              tau: float) -> int:
    n = 0
    for c, v in scores.items():
        lab = labels[c]
        if lab.labels.any():
            pos = {int(f): i for i, f in enumerate(lab.frames)}
            on = np.array([bool(lab.labels[pos[int(f)]]) if int(f) in pos else False for f in raw[c].frames])
            n += bool((np.where(np.isfinite(v), v, -np.inf)[on] > tau).any())
    return n


def _clip_auc(scores: Mapping[str, np.ndarray], raw: Mapping[str, ClipScores], labels: Mapping[str, ClipLabels],
              fps: Mapping[str, float], window_s: float) -> float:
    y, s = [], []
    for c, v in scores.items():
        f = raw[c].frames
        last = f >= f[-1] - window_s * fps.get(c, MODEL_RATE_HZ) + 1e-9
        w = np.asarray(v)[last]
        w = w[np.isfinite(w)]
        y.append(int(labels[c].labels.any()))
        s.append(w.max() if len(w) else -np.inf)
    y, s = np.array(y), np.array(s)
    return roc_auc(y, s) if 0 < y.sum() < len(y) else float("nan")


def run_folds(raw: Mapping[str, ClipScores], labels: Mapping[str, ClipLabels], cameras: Mapping[str, str],
              fps: Mapping[str, float], config: CVConfig | None = None, rows: Sequence[Row] | None = None,
              map_fn: Callable | None = None) -> tuple[dict[str, dict[str, ClipScores]], list[Fold]]:
    """Leave-one-camera-out: every clip's margin :math:`s_t - \\tau` per row, from the fold that held its camera out.

    Args:
        raw: ``{clip: raw scores}`` of every clip (the scores CSV of ``xen evaluate``).
        labels: ``{clip: labels}``; a clip with a labelled frame is a crash clip.
        cameras: ``{clip: camera}``.
        fps: ``{clip: source frame rate}``.
        config: What to fit and how (defaults: :class:`CVConfig`).
        rows: The methods (default: :func:`default_rows` of the columns every clip has).
        map_fn: ``map``-like ``(fn, items)`` to run the folds (a worker pool); default in turn here.

    Returns:
        ``({row: {clip: ClipScores with column 'margin'}}, [Fold per camera])``.
    """
    import functools

    config = config or CVConfig()
    missing = [c for c in raw if c not in cameras or not cameras[c]]
    if missing:
        raise XenError(f"cross-validation needs a camera per clip; none for {', '.join(sorted(missing)[:5])}"
                       f"{' ...' if len(missing) > 5 else ''} (meta.json 'camera' of the clips layout)")
    columns = set.intersection(*(set(s.columns) for s in raw.values()))
    rows = list(rows) if rows is not None else default_rows(columns)
    groups = sorted(set(cameras[c] for c in raw))
    if len(groups) < 2:
        raise XenError(f"cross-validation needs clips of at least two cameras, got {groups}")
    job = functools.partial(_fold, raw=raw, labels=labels, cameras=cameras, fps=fps, config=config, rows=rows)
    results = list((map_fn or map)(job, groups))
    out: dict[str, dict[str, ClipScores]] = {r.name: {} for r in rows}
    folds = []
    for fold, margins in results:
        folds.append(fold)
        for name, clips in margins.items():
            for c, (m, v) in clips.items():
                out[name][c] = ClipScores(raw[c].frames.copy(), {"margin": m, "score": v})
    order = list(raw)
    return {n: {c: d[c] for c in order if c in d} for n, d in out.items()}, folds


@dataclass
class Fitted:
    """What the benchmark fits on a set of clips: the cut-off, the calibration, every row's τ."""

    cutoff_hz: float
    calibration: object
    thresholds: dict[str, float]
    selection: dict[float, tuple[int, float]]
    normal_clips: list[str]


def fit(raw: Mapping[str, ClipScores], labels: Mapping[str, ClipLabels], fps: Mapping[str, float],
        clips: Sequence[str], config: CVConfig, rows: Sequence[Row]) -> Fitted:
    """Fit the pipeline on ``clips`` (the training folds, or every clip for the shipped calibration).

    The calibration of every calibrated column is fitted on the normal ones among ``clips`` for each candidate
    cut-off; the cut-off whose ``config.select_on`` row detects most crashes among ``clips`` at its budget τ
    is kept (ties: the higher clip AUC, then the lower cut-off); then every row's τ is set at the budget.
    """
    normal = {c: raw[c] for c in clips if not labels[c].labels.any()}
    if not normal:
        raise XenError("no normal clip to calibrate on")
    hours = _hours(normal, raw, fps)
    calibrated = sorted({c for r in rows if r.kind != "reference" for c in r.columns})
    select = next((r for r in rows if r.name == config.select_on), None)
    selection: dict[float, tuple[int, float]] = {}
    cals = {}
    for cutoff_hz in config.cutoffs_hz:
        cal = _calibrate(normal, calibrated, cutoff_hz, config)
        cals[cutoff_hz] = cal
        if select is None or len(config.cutoffs_hz) == 1:
            continue
        tr = row_scores(select, {c: raw[c] for c in clips}, cal, fps)
        tau = budget_threshold([tr[c] for c in normal], hours, config.budget_per_hour)
        selection[cutoff_hz] = (_detected(tr, raw, labels, tau),
                                _clip_auc(tr, raw, labels, fps, config.clip_window_s))
    cutoff_hz = (max(config.cutoffs_hz, key=lambda k: (selection[k][0], np.nan_to_num(selection[k][1], nan=-1), -k))
                 if selection else config.cutoffs_hz[0])
    cal = cals[cutoff_hz]
    taus = {}
    for r in rows:
        s = row_scores(r, normal, cal, fps)
        taus[r.name] = budget_threshold([s[c] for c in normal], hours, config.budget_per_hour)
    return Fitted(cutoff_hz, cal, taus, selection, list(normal))


def _fold(camera: str, raw, labels, cameras, fps, config: CVConfig, rows: Sequence[Row]):
    """One fold: fit on every camera but ``camera``, return its clips' margins (picklable for workers)."""
    train = [c for c in raw if cameras[c] != camera]
    test = [c for c in raw if cameras[c] == camera]
    try:
        f = fit(raw, labels, fps, train, config, rows)
    except XenError as e:
        raise XenError(f"fold {camera}: {e}") from None
    margins = {}
    for r in rows:
        s = row_scores(r, {c: raw[c] for c in test}, f.calibration, fps)
        margins[r.name] = {c: (np.asarray(s[c], float) - f.thresholds[r.name], np.asarray(s[c], float))
                           for c in test}
    return Fold(camera, test, f.cutoff_hz, f.thresholds, f.selection), margins


@dataclass
class ClipSummary:
    """What the bootstrap needs of one clip of one row."""

    crash: bool
    detected: bool
    onsets: int
    seconds: float
    clip_score: float
    time_to_alarm: float | None


def summarise(margins: Mapping[str, ClipScores], labels: Mapping[str, ClipLabels], fps: Mapping[str, float],
              window_s: float = 1.0) -> dict[str, ClipSummary]:
    """Per clip of one row: its events at margin > 0 (:func:`xen_core.eval.events.clip_events`) and its clip
    score, the maximum of its score (not the margin: a ranking needs no threshold) over the last ``window_s``."""
    out = {}
    for c, s in margins.items():
        r = fps.get(c, MODEL_RATE_HZ)
        e = clip_events(c, s.columns["margin"], s.frames, labels[c], 0.0, r, window_s)
        score = clip_events(c, s.columns["score"], s.frames, labels[c], 0.0, r, window_s).clip_score
        out[c] = ClipSummary(e.crash, e.detected, e.onsets, e.duration_s, score, e.time_to_alarm)
    return out


def _stats(summ: Sequence[ClipSummary]) -> dict[str, float]:
    crash = [s for s in summ if s.crash]
    normal = [s for s in summ if not s.crash]
    hours = sum(s.seconds for s in normal) / 3600.0
    y = np.array([1] * len(crash) + [0] * len(normal))
    cs = np.array([s.clip_score for s in crash + normal], float)
    cs = np.where(np.isfinite(cs), cs, -np.inf)
    return {"detection_rate": float(np.mean([s.detected for s in crash])) if crash else float("nan"),
            "false_alarms_per_hour": sum(s.onsets for s in normal) / hours if hours else float("nan"),
            "clip_auc": roc_auc(y, cs) if crash and normal else float("nan")}


def bootstrap(per_row: Mapping[str, Mapping[str, ClipSummary]], n_boot: int = 2000, seed: int = 0,
              compare_to: Sequence[str] = ()) -> dict[str, dict]:
    """95 % intervals of every row's statistics, and of its clip-AUC difference to each of ``compare_to``.

    Stratified: crash and normal clips are resampled separately, with the same draws for every row (a
    paired bootstrap), so differences between rows are measured on the same resampled sets.
    """
    rng = np.random.default_rng(seed)
    names = list(per_row)
    clips = list(next(iter(per_row.values())))
    crash = [c for c in clips if per_row[names[0]][c].crash]
    normal = [c for c in clips if not per_row[names[0]][c].crash]
    draws = {n: {k: [] for k in ("detection_rate", "false_alarms_per_hour", "clip_auc")} for n in names}
    for _ in range(n_boot):
        pick = list(rng.choice(crash, len(crash))) + list(rng.choice(normal, len(normal)))
        for n in names:
            st = _stats([per_row[n][c] for c in pick])
            for k, v in st.items():
                draws[n][k].append(v)
    out = {}
    for n in names:
        point = _stats([per_row[n][c] for c in clips])
        r = {}
        for k, v in point.items():
            d = np.asarray(draws[n][k], float)
            d = d[np.isfinite(d)]
            r[k] = {"value": v, "ci": [float(np.quantile(d, 0.025)), float(np.quantile(d, 0.975))] if len(d)
                    else [float("nan"), float("nan")]}
        r["vs"] = {}
        for m in compare_to:
            if m == n or m not in draws:
                continue
            d = np.asarray(draws[n]["clip_auc"], float) - np.asarray(draws[m]["clip_auc"], float)
            d = d[np.isfinite(d)]
            lo, hi = (float(np.quantile(d, 0.025)), float(np.quantile(d, 0.975))) if len(d) else (np.nan, np.nan)
            r["vs"][m] = {"clip_auc_diff": point["clip_auc"] - _stats([per_row[m][c] for c in clips])["clip_auc"],
                          "ci": [lo, hi], "within_noise": bool(lo <= 0 <= hi)}
        out[n] = r
    return out


def cross_validate(raw: Mapping[str, ClipScores], labels: Mapping[str, ClipLabels], cameras: Mapping[str, str],
                   fps: Mapping[str, float], config: CVConfig | None = None, headline: str | None = None,
                   rows: Sequence[Row] | None = None, map_fn: Callable | None = None) -> dict:
    """The benchmark: :func:`run_folds`, each row's held-out events and their bootstrap intervals.

    Returns a JSON-able dict: ``config``, ``folds`` (camera, clips, cut-off, τ per row), ``rows`` (per row:
    kind, crashes detected, normal clips alarmed, false alarms, hours, clip AUC, time to alarm, intervals,
    the differences to the references and to ``headline``), and ``margins`` (per row, per clip).
    """
    config = config or CVConfig()
    margins, folds = run_folds(raw, labels, cameras, fps, config, rows, map_fn)
    rows = list(rows) if rows is not None else default_rows(
        set.intersection(*(set(s.columns) for s in raw.values())))
    headline = headline or config.select_on
    per_row = {n: summarise(m, labels, fps, config.clip_window_s) for n, m in margins.items()}
    refs = [r.name for r in rows if r.kind == "reference"]
    boot = bootstrap(per_row, config.n_boot, config.seed, compare_to=refs + ([headline] if headline in per_row else []))
    out_rows = {}
    for r in rows:
        summ = per_row[r.name]
        crash = {c: s for c, s in summ.items() if s.crash}
        normal = {c: s for c, s in summ.items() if not s.crash}
        ttas = [s.time_to_alarm for s in crash.values() if s.detected and s.time_to_alarm is not None]
        out_rows[r.name] = {
            "kind": r.kind, "columns": list(r.columns),
            "crashes_detected": sum(s.detected for s in crash.values()), "n_crash": len(crash),
            "detected_clips": [c for c, s in crash.items() if s.detected],
            "normal_clips_alarmed": sum(s.onsets > 0 for s in normal.values()), "n_normal": len(normal),
            "alarmed_normal_clips": [c for c, s in normal.items() if s.onsets > 0],
            "false_alarms": sum(s.onsets for s in normal.values()),
            "normal_hours": sum(s.seconds for s in normal.values()) / 3600.0,
            "time_to_alarm_s": float(np.median(ttas)) if ttas else None,
            **boot[r.name],
        }
        vs = out_rows[r.name]["vs"]
        out_rows[r.name]["beats_references"] = (None if r.kind == "reference" else
                                                all(vs[m]["clip_auc_diff"] > 0 for m in refs if m in vs))
    return {"config": {"cutoffs_hz": list(config.cutoffs_hz), "budget_per_hour": config.budget_per_hour,
                       "lowpass_start": config.lowpass_start, "novelty": list(config.novelty),
                       "novelty_settings": list(config.novelty_settings), "select_on": config.select_on,
                       "n_boot": config.n_boot, "seed": config.seed, "clip_window_s": config.clip_window_s},
            "headline": headline,
            "cameras": {g: sorted(c for c in raw if cameras[c] == g) for g in sorted(set(cameras[c] for c in raw))},
            "folds": [{"camera": f.camera, "test_clips": f.test_clips, "cutoff_hz": f.cutoff_hz,
                       "thresholds": f.thresholds,
                       "selection": {str(k): list(v) for k, v in f.selection.items()}} for f in folds],
            "rows": out_rows,
            "margins": {n: {c: _json_list(s.columns["margin"]) for c, s in m.items()} for n, m in margins.items()},
            "scores": {n: {c: _json_list(s.columns["score"]) for c, s in m.items()} for n, m in margins.items()}}


def _json_list(v: np.ndarray) -> list[float | None]:
    return [None if not np.isfinite(x) else float(x) for x in v]
