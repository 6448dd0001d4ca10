"""The report of a camera-grouped cross-validation (:func:`xen_core.eval.crossval.cross_validate`): its Markdown
tables, and the camera dependence of each calibrated score on the normal clips."""
from __future__ import annotations

from typing import Mapping

import numpy as np

from xen_core.scores.io import ClipLabels


def _ci(d: Mapping, pct: bool = False, digits: int = 2) -> str:
    v, (lo, hi) = d["value"], d["ci"]
    if v is None or not np.isfinite(v):
        return "–"
    k = 100.0 if pct else 1.0
    fmt = f"{{:.{0 if pct else digits}f}}"
    return f"{fmt.format(k * v)} [{fmt.format(k * lo)}, {fmt.format(k * hi)}]"


def camera_dependence(result: Mapping, sources: Mapping[str, str], labels: Mapping[str, ClipLabels]) -> dict:
    """``{expert, baseline or cue row: {source video: mean normalised score}}`` on the normal clips, each under the
    calibration of the fold that held its camera out."""
    out: dict[str, dict[str, float]] = {}
    for name, r in result["rows"].items():
        if r["kind"] not in ("expert", "baseline", "cue"):
            continue
        per: dict[str, list[float]] = {}
        for c, v in result["scores"][name].items():
            z = np.array([np.nan if x is None else x for x in v], float)
            z = z[np.isfinite(z)]
            if not labels[c].labels.any() and len(z):
                per.setdefault(sources.get(c, c), []).append(float(z.mean()))
        out[name] = {v: float(np.mean(x)) for v, x in sorted(per.items())}
    return out


def crossval_markdown(result: Mapping, title: str = "camera-grouped cross-validation",
                      dependence: Mapping | None = None) -> str:
    """The held-out tables of :func:`~xen_core.eval.crossval.cross_validate` as Markdown."""
    cfg, rows = result["config"], result["rows"]
    head = result["headline"]
    refs = [n for n, r in rows.items() if r["kind"] == "reference"]
    any_r = next(iter(rows.values()))
    lines = [f"# {title}", "",
             f"{len(result['cameras'])} cameras, {any_r['n_crash']} crash clips, {any_r['n_normal']} normal clips "
             f"({60 * any_r['normal_hours']:.1f} min). Leave one camera out: for each camera, the normalisation "
             f"(KDE), the int/beh low-pass cut-off (of {', '.join(f'{c:g}' for c in cfg['cutoffs'])} Hz, the one "
             f"that detects most training crashes with {cfg['select_on']}) and every row's τ (the lowest with at "
             f"most {cfg['budget_per_hour']:g} false alarms per hour on the training normal clips) are fitted on "
             "the other cameras' clips; its own clips are scored with them. Each clip is scored once, by the fold "
             "that held its camera out.", "",
             f"Intervals: 95 %, stratified bootstrap over clips ({cfg['n_boot']} resamples, paired across rows). "
             "*Δ clip AUC*: the difference to the constant-velocity reference and to the headline row "
             f"({head}), with its interval; *noise* where that interval holds 0. A method counts only where it "
             "beats every reference (last column).", "",
             "| method | crashes detected | detection % [CI] | normal clips alarmed | false alarms (per h [CI]) | "
             f"clip AUC [CI] | Δ vs cv_box [CI] | Δ vs {head} [CI] | time to alarm (s) | beats refs |",
             "|---|---|---|---|---|---|---|---|---|---|"]

    def delta(r: Mapping, other: str) -> str:
        d = r["vs"].get(other)
        if d is None or not np.isfinite(d["clip_auc_diff"]):
            return "–"
        return (f"{d['clip_auc_diff']:+.2f} [{d['ci'][0]:+.2f}, {d['ci'][1]:+.2f}]"
                + (" noise" if d["within_noise"] else ""))

    for name, r in rows.items():
        label = f"*{name}* (reference)" if r["kind"] == "reference" else (f"**{name}**" if name == head else name)
        fa = r["false_alarms_per_hour"]
        tta = r["time_to_alarm_s"]
        lines.append(
            f"| {label} | {r['crashes_detected']}/{r['n_crash']} | {_ci(r['detection_rate'], pct=True)} | "
            f"{r['normal_clips_alarmed']}/{r['n_normal']} | {r['false_alarms']} ({_ci(fa, digits=0)}) | "
            f"{_ci(r['clip_auc'])} | {delta(r, 'cv_box')} | {delta(r, head)} | "
            f"{'–' if tta is None else f'{tta:.2f}'} | "
            f"{'' if r['beats_references'] is None else ('yes' if r['beats_references'] else '**no**')} |")
    lines += ["", "## Folds", "", f"| held-out camera | clips | cut-off (Hz) | τ of {head} | training detection per cut-off |",
              "|---|---|---|---|---|"]
    for f in result["folds"]:
        sel = ", ".join(f"{k} Hz: {v[0]}" for k, v in f["selection"].items())
        lines.append(f"| {f['camera']} | {len(f['test_clips'])} | {f['cutoff']:g} | "
                     f"{f['thresholds'].get(head, float('nan')):.3f} | {sel} |")
    if dependence:
        videos = sorted({v for d in dependence.values() for v in d})
        lines += ["", "## Camera dependence: mean normalised score per normal video (held-out calibration, σ)", "",
                  "| column | " + " | ".join(_video_name(v) for v in videos) + " |", "|---|" + "---|" * len(videos)]
        for name, d in dependence.items():
            lines.append(f"| {name} | " + " | ".join("–" if v not in d else f"{d[v]:+.2f}" for v in videos) + " |")
    return "\n".join(lines) + "\n"


def _video_name(p: str) -> str:
    """A source video's short name (its file stem)."""
    from pathlib import Path

    return Path(p).stem
