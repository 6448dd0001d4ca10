"""``xen evaluate``: score a data set with every expert, fuse each variant, and report (paper Sec. 6).

The report follows the shape of the paper's tables, measured with the
realistic protocol (no per-clip min-max):

* Table 2: AUC and F1 per method (the single experts, Xen-S, Xen-SI,
  Xen-SIB, and the ★ variants with ``--start immediate``);
* Table 3: the same split into ego-involved and non-ego-involved clips;
* Table 4: AUC and F1 per DoTA category (ST ... UK and their -N counterparts).

F1 is measured at the calibrated threshold (τ_exp for a single expert, the
ensemble τ for a fused variant), as a deployed detector would alarm; the
best-F1 is in ``report.json`` too.

Scoring runs each expert's streaming scorer frame by frame at the model
rate, exactly as the ROS nodes do: the frames drive the clock, and each
kept frame's boxes (by frame number) go to the interaction and behavior
experts. A clip without tracks gives the object experts no boxes (score 0).
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterable, Mapping, Sequence


from xen_core import MODEL_RATE_HZ
from xen_core.experts import CALIBRATED_COLUMNS, LOWPASS_COLUMNS, colours
from xen_core.scores.calibration import Calibration
from xen_core.eval.datasets import EvalClip
from xen_core.errors import XenError
from xen_core.fusion.kalman import VARIANTS, XenFusion, fuse_clip
from xen_core.eval.metrics import DOTA_CODES, evaluate
from xen_core.scores.io import ClipLabels, ClipScores

CATEGORY_ORDER = list(DOTA_CODES) + [c + "-N" for c in DOTA_CODES]


@dataclass
class Method:
    """A row of the report: a name, the score column and the clips' scores, and its threshold."""

    name: str
    scores: dict[str, ClipScores]
    column: str
    threshold: float


def method_name(variant: str, start: str) -> str:
    return f"Xen-{variant}" + ("*" if start == "immediate" else "")


def fuse_variants(raw: Mapping[str, ClipScores], calibration: Calibration, variants: Sequence[str],
                  starts: Sequence[str], operating_point=None) -> dict[str, dict[str, ClipScores]]:
    """``{method name: {clip: fused ClipScores (with z_ columns)}}`` for each variant and start mode.

    ``operating_point`` (:class:`~xen_core.fusion.operating_point.OperatingPoint`): the fused thresholds, where
    it applies to a variant, start mode and calibration; elsewhere the paper's rule (Sec. 5.2).
    """
    out = {}
    for v in variants:
        if v not in VARIANTS:
            raise XenError(f"unknown variant {v!r}; expected any of {','.join(VARIANTS)}")
        for start in starts:
            tau = operating_point.threshold_for(VARIANTS[v], start, calibration)[0] if operating_point else None
            fusion = XenFusion(calibration, VARIANTS[v], start, tau)
            out[method_name(v, start)] = {c: fuse_clip(fusion, s, normalized=True) for c, s in raw.items()}
    return out


def methods(raw: Mapping[str, ClipScores], fused: Mapping[str, Mapping[str, ClipScores]],
            calibration: Calibration, labels: Mapping[str, ClipLabels] | None = None,
            fps: Mapping[str, float] | None = None) -> list[Method]:
    """Rows: the trivial references, each single expert at its raw τ, then every fused variant at the ensemble τ.

    A single expert is scored as the fusion sees it: int/beh after the low-pass. The references
    (:mod:`xen_core.eval.events`: ``time`` since the clip start, the ``cv_box`` constant-velocity box
    reference when scored) come first, at the α-quantile of their values on the normal clips.
    """
    from xen_core.eval.events import reference_threshold, time_since_start
    from xen_core.scores.lowpass import smooth_clip

    rows = []
    if labels is not None:
        refs = {"time": {c: ClipScores(s.frames, {"time": time_since_start(s, (fps or {}).get(c, MODEL_RATE_HZ))})
                         for c, s in raw.items()}}
        if all("cv_box" in c.columns for c in raw.values()):
            refs["cv_box"] = {c: ClipScores(s.frames, {"cv_box": s.columns["cv_box"]}) for c, s in raw.items()}
        for name, sc in refs.items():
            rows.append(Method(name, sc, name, reference_threshold(sc, labels, name, calibration.alpha)))
    for e in CALIBRATED_COLUMNS:
        if e not in calibration.columns or not all(e in c.columns for c in raw.values()):
            continue
        cal = calibration[e]
        sc = {}
        for name, c in raw.items():
            v = c.columns[e]
            if e in LOWPASS_COLUMNS:
                v = smooth_clip(v, calibration.model_rate_hz, calibration.cutoff_hz, calibration.lowpass_order,
                                calibration.lowpass_start)
            sc[name] = ClipScores(c.frames, {e: v})
        rows.append(Method(e, sc, e, cal.threshold))
    for name, clips in fused.items():
        first = next(iter(clips.values()))
        rows.append(Method(name, dict(clips), "score", float(first.columns["threshold"][0])))
    return rows


def build_report(rows: Sequence[Method], labels: Mapping[str, ClipLabels], calibration: Calibration,
                 fps: Mapping[str, float] | None = None) -> dict:
    """Metrics of every row, overall, by ego and by category, and its alarm events (:mod:`xen_core.eval.events`).

    Empty expert cells count as normal (its mean). A row ``counts`` where it beats every reference on
    frame AUC and on clip AUC (``beats_references``).
    """
    from xen_core.eval.events import REFERENCES, beats, event_metrics

    report: dict = {"protocol": "realistic", "n_clips": len(labels), "methods": {}}
    rates = {c: (fps or {}).get(c, MODEL_RATE_HZ) for c in labels}
    for m in rows:
        fill = calibration[m.column].mean if m.column in calibration.columns else None
        r = evaluate(m.scores, labels, m.column, "realistic", m.threshold, fill)
        r["events"] = event_metrics(m.scores, labels, m.column, m.threshold, rates)
        r["reference"] = m.name in REFERENCES
        report["methods"][m.name] = r
    refs = [r for r in report["methods"].values() if r["reference"]]
    for r in report["methods"].values():
        if not r["reference"]:
            r["beats_references"] = {"auc": beats(r, refs, "auc"),
                                     "clip_auc": beats(r["events"], [x["events"] for x in refs], "clip_auc")}
    return report


def _cell(d: Mapping | None, key: str) -> str:
    if d is None or key not in d or d[key] is None or (isinstance(d[key], float) and math.isnan(d[key])):
        return "-"
    return f"{100 * d[key]:.1f}"


def _yes(v: bool | None) -> str:
    return "–" if v is None else ("yes" if v else "**no**")


def events_markdown(ms: Mapping[str, dict]) -> list[str]:
    """The alarm-event table: what a planner sees at each row's operating point."""
    any_r = next(iter(ms.values()))["events"]
    lines = ["", f"## Alarm events at the operating point ({any_r['n_crash']} crash clip(s), {any_r['n_normal']} "
             f"normal clip(s), {60 * any_r['normal_hours']:.1f} min of normal driving)", "",
             "Alarm = score > τ. *detected*: the alarm is on during the labelled anomaly; *time to alarm*: from the "
             "anomaly start to the first alarm (median, s); *clip AUC*: crash vs normal clips, each scored by its "
             f"maximum over the last {any_r['clip_window_s']:g} s. References (`time` since the clip start, the "
             "`cv_box` constant-velocity box reference) use the α-quantile of their values on the normal clips as τ. "
             "A method counts only where it beats every reference (last two columns).", "",
             "| Method | τ | crashes detected | time to alarm (s) | normal clips alarmed | false alarms / h | "
             "clip AUC | beats refs: AUC | clip AUC |", "|---|---|---|---|---|---|---|---|---|"]
    for name, r in ms.items():
        e = r["events"]
        tta = e["time_to_alarm_s"]["median"]
        fah = e["false_alarms_per_hour"]
        b = r.get("beats_references", {})
        lines.append(f"| {'*' + name + '* (reference)' if r.get('reference') else name} | {e['threshold']:.3g} | "
                     f"{e['crashes_detected']}/{e['n_crash']} | {'–' if tta is None else f'{tta:.2f}'} | "
                     f"{e['normal_clips_alarmed']}/{e['n_normal']} | {'–' if fah is None else f'{fah:.0f}'} | "
                     f"{_cell(e, 'clip_auc')} | {_yes(b.get('auc')) if b else ''} | "
                     f"{_yes(b.get('clip_auc')) if b else ''} |")
    return lines


def report_markdown(report: dict, title: str = "xen evaluation") -> str:
    """The tables of ``report.json`` as Markdown, in the shape of the paper's Tables 2-4."""
    ms = report["methods"]
    lines = [f"# {title}", "",
             f"Realistic protocol (no per-clip min-max), {report['n_clips']} clip(s). AUC and F1 in %; F1 at the "
             "calibrated threshold (τ_exp for a single expert, the ensemble τ for Xen). `*`: filtering from "
             "frame 1 (`--start immediate`).", "",
             "## Overall (Table 2)", "", "| Method | AUC | F1 | best F1 | frames |", "|---|---|---|---|---|"]
    for name, r in ms.items():
        lines.append(f"| {name} | {_cell(r, 'auc')} | {_cell(r, 'f1')} | {_cell(r, 'best_f1')} | {r['n_frames']} |")
    if any("events" in r for r in ms.values()):
        lines += events_markdown(ms)
    if any("by_ego" in r for r in ms.values()):
        lines += ["", "## Ego involved vs non-ego involved (Table 3)", "",
                  "| Method | ego AUC | ego F1 | non-ego AUC | non-ego F1 |", "|---|---|---|---|---|"]
        for name, r in ms.items():
            e = r.get("by_ego", {})
            lines.append(f"| {name} | {_cell(e.get('ego'), 'auc')} | {_cell(e.get('ego'), 'f1')} | "
                         f"{_cell(e.get('non_ego'), 'auc')} | {_cell(e.get('non_ego'), 'f1')} |")
    cats = [c for c in CATEGORY_ORDER if any(c in r.get("by_category", {}) for r in ms.values())]
    cats += sorted({c for r in ms.values() for c in r.get("by_category", {})} - set(cats))
    if cats:
        for metric, label in (("auc", "AUC"), ("f1", "F1")):
            lines += ["", f"## Per category, {label} (Table 4)", "", "| Method | " + " | ".join(cats) + " |",
                      "|---|" + "---|" * len(cats)]
            for name, r in ms.items():
                bc = r.get("by_category", {})
                lines.append(f"| {name} | " + " | ".join(_cell(bc.get(c), metric) for c in cats) + " |")
    return "\n".join(lines) + "\n"


def plot_clip(path: Path, clip: str, fused: ClipScores, labels: ClipLabels | None, columns: Iterable[str],
              title: str | None = None) -> None:
    """One PNG: each fused column's normalised score, the fused score, τ, and the labelled anomaly shaded."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(9, 3.6), dpi=100)
    f = fused.frames
    colors = colours()
    for e in columns:
        z = fused.columns.get(f"z_{e}")
        if z is not None:
            ax.plot(f, z, lw=1, alpha=0.8, color=colors[e], label=f"{e} (normalised)")
    ax.plot(f, fused.columns["score"], lw=2.2, color="black", label="Xen score")
    tau = float(fused.columns["threshold"][0])
    ax.axhline(tau, color="red", ls="--", lw=1.2, label=f"τ = {tau:.2f}")
    if labels is not None and labels.labels.any():
        on = labels.frames[labels.labels == 1]
        ax.axvspan(on.min(), on.max(), color="red", alpha=0.12, label="labelled anomaly")
    ax.set_xlabel("frame")
    ax.set_ylabel("score (σ of normal data)")
    ax.set_title(title or clip)
    ax.legend(loc="upper left", fontsize=7, ncol=3)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    plt.close(fig)


def write_report(out_dir: Path, raw: Mapping[str, ClipScores], labels: Mapping[str, ClipLabels],
                 calibration: Calibration, variants: Sequence[str], starts: Sequence[str],
                 plot_method: str | None = None, title: str = "xen evaluation",
                 fps: Mapping[str, float] | None = None, operating_point=None,
                 map_fn: Callable[[Callable, list], Iterable] | None = None) -> dict:
    """Fuse, measure and write ``report.json``, ``report.md``, ``scores.csv``, one PNG per clip and
    ``detection.png`` (detection rate against false alarms per hour as τ moves, every row).

    Args:
        fps: Source frame rate of each clip (frame numbers to seconds); default the model rate.
        operating_point: Fused thresholds (:func:`fuse_variants`); None: the paper's rule everywhere.
        map_fn: ``map``-like ``(fn, items)`` that draws the per-clip plots (``WorkerPool.map``: on the Ray
            workers); default here, one after the other.
    """
    from xen_core.eval.events import detection_curve, plot_detection_curves
    from xen_core.scores.io import write_scores_csv

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    fps = {c: (fps or {}).get(c, MODEL_RATE_HZ) for c in raw}
    fused = fuse_variants(raw, calibration, variants, starts, operating_point)
    rows = methods(raw, fused, calibration, labels, fps)
    report = build_report(rows, labels, calibration, fps)
    ms = report["methods"]
    if any(ms[m.name]["events"]["n_crash"] and ms[m.name]["events"]["n_normal"] for m in rows):
        curves = {m.name: detection_curve(m.scores, labels, m.column, fps) for m in rows}
        report["detection_curves"] = curves
        points = {n: (ms[n]["events"]["false_alarms_per_hour"], ms[n]["events"]["crashes_detected"]
                      / ms[n]["events"]["n_crash"]) for n in curves}
        plot_detection_curves(out_dir / "detection.png", curves, points, title)
    report["variants"], report["starts"] = list(variants), list(starts)
    report["operating_point"] = operating_point.to_dict() if operating_point else None
    for v in variants:
        for st in starts:
            why = (operating_point.threshold_for(VARIANTS[v], st, calibration)[1] if operating_point
                   else "no operating point given")
            report["methods"][method_name(v, st)]["threshold_rule"] = (
                "fused score (operating point)" if not why else f"paper Sec. 5.2 ({why})")
    report["calibration"] = calibration.to_dict()
    (out_dir / "report.json").write_text(json.dumps(report, indent=2) + "\n")
    (out_dir / "report.md").write_text(report_markdown(report, title))
    write_scores_csv(out_dir / "scores.csv", raw)
    # plot the shipped configuration (the fusion node's start mode) when it was evaluated
    name = plot_method or method_name(variants[-1], "immediate" if "immediate" in starts else starts[0])
    columns = VARIANTS[variants[-1]]
    plots = out_dir.resolve() / "plots"  # absolute: a worker's working directory is not ours
    jobs = [(plots / f"{clip}.png", clip, f, labels.get(clip), columns, f"{clip}: {name}")
            for clip, f in fused[name].items()]
    list((map_fn or map)(plot_clip_job, jobs))
    return report


def plot_clip_job(job: tuple) -> None:
    """:func:`plot_clip` of one ``(path, clip, fused, labels, columns, title)`` tuple (picklable, for workers)."""
    plot_clip(*job)


def score_clip(clip: EvalClip, scorers: Mapping[str, object], model_rate_hz: float = MODEL_RATE_HZ) -> ClipScores:
    """Score one clip with every scorer, frame by frame at the model rate (the frames drive the clock).

    Args:
        clip: Where the frames and tracks are.
        scorers: ``{registry name: scorer}`` (experts and baselines, :func:`xen_core.experts.offline.load_scorers`).
        model_rate_hz: Model rate in Hz.
    """
    from xen_core.experts import get
    from xen_core.experts.offline import clip_frames, score_frames

    tracks = None
    if any("boxes" in get(n).inputs for n in scorers):
        tracks = {}  # a clip without tracks gives the box experts frames with no object
        if clip.tracks is not None:
            from xen_core.inputs.tracks import read_tracks
            from xen_core.inputs.video import iter_frames

            h, w = next(iter_frames(clip.frames, clip.fps, model_rate_hz)).image.shape[:2]
            tracks = next(iter(read_tracks(clip.tracks, "csv", (w, h), clip.fps).values())).boxes
    return score_frames(scorers, clip_frames(clip.frames, tracks, fps=clip.fps, model_rate_hz=model_rate_hz),
                        desc=clip.name)
