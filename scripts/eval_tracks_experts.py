#!/usr/bin/env python3
"""False alarms on held-out normal traffic and AUC on injected anomalies for the interaction and behavior experts.

    python scripts/eval_tracks_experts.py --tracks ../shared/data/kitti_tracking/label_02/00{13..15}.txt \
        [--jaad test] [--interaction CKPT] [--behavior CKPT] [--variants 10] [--seed 0] [-o out/eval_tracks.json]

1. False alarms: every held-out clip (normal traffic, not seen in training) is streamed frame by frame
   through each expert, exactly as ``xen score``; the raw score is low-passed as the fusion sees it
   (order-2 Butterworth, cut-off and start from the checkpoint's calibration) and compared with the expert's
   calibrated threshold tau. Reported: the fraction of scored frames above tau (the design value is
   1 - alpha = 5% on the training data), for the low-passed and for the raw score.
2. Injected anomalies, per held-out clip ``--variants`` seeded copies per type:
   * ``swerve``: one track (seen for >= 30 consecutive frames) swerves sideways: its centre moves by
     ``A`` box widths along a half sine over 1 s (out and back, peak lateral speed ~1.6 widths/s);
   * ``collision``: two tracks present together for >= 26 frames: over 1 s the second one's box closes
     onto the first (centre and size interpolated linearly to coincide); at contact the first one is
     pushed sideways by 0.3 of its width over 0.2 s (and stays displaced), the second stays stuck to it
     for 0.5 s, then disappears (wreck occluded / lost by the tracker).
   Positives are the manipulated frames of each variant, scored by streaming the whole variant clip from
   its first frame; negatives are all frames of the unmodified held-out clips. Reported: frame-level
   ROC AUC (sklearn) of the raw and of the low-passed score, for each expert (behavior also unscaled,
   the FOL score) on each anomaly type, and for an untrained (random-init, seed 0) model of the same
   architecture as a sanity baseline.
"""
from __future__ import annotations

import argparse
import copy
import json
import sys
import time
from pathlib import Path

import numpy as np
import torch

from xen_core.experts.behavior.model import BehaviorModel
from xen_core.experts.behavior.scorer import BehaviorScorer
from xen_core.experts.behavior.train import score_modes
from xen_core.experts.interaction.model import GRUAE
from xen_core.experts.interaction.scorer import InteractionScorer
from xen_core.scores.lowpass import smooth_clip
from xen_core.experts.offline import score_track_clips
from xen_core.inputs.tracks import TrackClip, read_tracks

SWERVE_LEN = 10  # steps (1 s at 10 Hz)
COLLIDE_LEN = 10
STUCK_LEN = 5


def _runs(clip: TrackClip, tid: int) -> list[list[int]]:
    frames = sorted(f for f, b in clip.boxes.items() if tid in b)
    runs, cur = [], []
    for f in frames:
        if cur and f != cur[-1] + 1:
            runs.append(cur)
            cur = []
        cur.append(f)
    return runs + ([cur] if cur else [])


def inject_swerve(clip: TrackClip, rng: np.random.Generator, amplitude: float):
    """A half-sine lateral excursion of ``amplitude`` box widths over SWERVE_LEN frames of one long track."""
    cands = [(t, r) for t in clip.track_ids() for r in _runs(clip, t) if len(r) >= 30]
    if not cands:
        return None
    tid, run = cands[rng.integers(len(cands))]
    s = int(rng.integers(run[0] + 10, run[-1] - SWERVE_LEN - 5 + 1))
    out = copy.deepcopy(clip)
    sign = rng.choice([-1.0, 1.0])
    for k in range(SWERVE_LEN + 1):
        b = out.boxes[s + k][tid]
        b[0] += sign * amplitude * b[2] * np.sin(np.pi * k / SWERVE_LEN)
    return out, list(range(s, s + SWERVE_LEN + 1)), (tid,)


def inject_collision(clip: TrackClip, rng: np.random.Generator, push: float = 0.3):
    """Track j closes onto track i over COLLIDE_LEN frames and hits it.

    The centre and size of j are interpolated linearly onto i's; at contact i is pushed by ``push`` of its
    width along the approach direction over 2 frames (and keeps that offset: it was displaced), j stays
    stuck to i for STUCK_LEN frames and then disappears (wreck occluded / lost by the tracker).
    """
    need = COLLIDE_LEN + STUCK_LEN + 1
    present = {t: set(f for f, b in clip.boxes.items() if t in b) for t in clip.track_ids()}
    cands = []
    ids = sorted(present)
    for n, i in enumerate(ids):
        for j in ids[n + 1:]:
            common = sorted(present[i] & present[j])
            run: list[int] = []
            for f in common:
                run = run + [f] if run and f == run[-1] + 1 else [f]
                if len(run) >= need + 10:
                    cands.append((i, j, run[0]))
                    break
    if not cands:
        return None
    i, j, f0 = cands[rng.integers(len(cands))]
    if rng.random() < 0.5:
        i, j = j, i
    s = f0 + 10
    out = copy.deepcopy(clip)
    contact = s + COLLIDE_LEN
    direction = np.sign(out.boxes[contact][i][0] - out.boxes[s][j][0]) or 1.0
    dx = push * out.boxes[contact][i][2] * direction
    for f in sorted(out.boxes):
        if f > contact and i in out.boxes[f]:
            out.boxes[f][i] = out.boxes[f][i] + np.array([dx * min(1.0, (f - contact) / 2), 0, 0, 0])
    for k in range(need):
        bi, bj = out.boxes[s + k][i], out.boxes[s + k][j]
        a = min(1.0, k / COLLIDE_LEN)
        out.boxes[s + k][j] = bj + a * (bi - bj)
    for f in list(out.boxes):
        if f >= s + need:
            out.boxes[f].pop(j, None)
    return out, list(range(s, s + need)), (min(i, j), max(i, j))


def _units(scorer, clip: TrackClip, frames=None):
    """Per-frame unit scores: {frame: {unit: score}} (pairs for interaction, objects for behavior)."""
    scorer.reset()
    out = {}
    for fr in clip.frames(10.0, 10.0):
        f = fr.index
        scorer.update(fr)
        if frames is None or f in frames:
            if hasattr(scorer, "last_pairs"):
                out[f] = {(min(i, j), max(i, j)): l for i, j, _, l in scorer.last_pairs}
            else:
                out[f] = {(t,): v for t, v in scorer.last_object_scores.items()}
    return out


def unit_level(int_s, beh_s, clips, injected) -> dict:
    res = {}
    for ex, scorer in (("int", int_s), ("beh", beh_s)):
        if scorer is None:
            continue
        neg = np.array([v for c in clips.values() for fr in _units(scorer, c).values() for v in fr.values()])
        for kind, lst in injected.items():
            pos = []
            for c, frames, unit in lst:
                for fr in _units(scorer, c, set(frames)).values():
                    if ex == "int" and kind == "swerve":  # every queued pair with the swerving track
                        pos += [v for u, v in fr.items() if unit[0] in u]
                    elif ex == "beh" and kind == "collision":  # either of the two colliding objects
                        pos += [v for u, v in fr.items() if u[0] in unit]
                    elif tuple(unit) in fr:
                        pos.append(fr[tuple(unit)])
            res[f"{ex}/{kind}"] = {"auc": auc(neg, np.array(pos)), "positives": len(pos), "negatives": len(neg)}
    return res


def auc(neg: np.ndarray, pos: np.ndarray) -> float:
    from sklearn.metrics import roc_auc_score

    neg, pos = neg[np.isfinite(neg)], pos[np.isfinite(pos)]
    return float(roc_auc_score(np.r_[np.zeros(len(neg)), np.ones(len(pos))], np.r_[neg, pos]))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tracks", nargs="+", default=[], help="held-out KITTI label_02 files (normal traffic)")
    ap.add_argument("--jaad", default=None, metavar="SPLIT",
                    help="also the held-out JAAD videos of this split (test: never trained or validated on), from "
                         "../shared/data/jaad_tracks (pedestrian ground truth, 30 fps)")
    ap.add_argument("--interaction", default=None, help="interaction checkpoint (default: shipped)")
    ap.add_argument("--behavior", default=None, help="behavior checkpoint (default: shipped)")
    ap.add_argument("--variants", type=int, default=10, help="injected copies per clip and anomaly type")
    ap.add_argument("--swerve-amplitude", type=float, default=1.0, help="swerve peak, in box widths")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--only", choices=["int", "beh"], default=None, help="evaluate one expert only")
    ap.add_argument("-o", "--output", type=Path, default=None, help="write the results as JSON")
    args = ap.parse_args(argv)
    torch.set_num_threads(1)
    t0 = time.time()
    clips = read_tracks(args.tracks, "kitti") if args.tracks else {}
    if args.jaad:
        from xen_core.inputs.tracks.jaad import read_jaad
        from xen_core.eval.recalibrate import shared_data_root

        clips.update(read_jaad(shared_data_root() / "jaad_tracks", args.jaad))
    if not clips:
        ap.error("give --tracks and/or --jaad")
    rng = np.random.default_rng(args.seed)
    injected: dict[str, list[tuple[TrackClip, list[int], tuple]]] = {"swerve": [], "collision": []}
    for name, clip in clips.items():
        if clip.fps not in (None, 10.0):
            continue  # the injections are written for clips at the model rate (KITTI); JAAD (30 fps): false alarms only
        for v in range(args.variants):
            for kind in injected:
                r = inject_swerve(clip, rng, args.swerve_amplitude) if kind == "swerve" else inject_collision(clip, rng)
                if r is not None:
                    r[0].name = f"{name}_{kind}{v}"
                    # Scores are causal (tested), so frames after the anomaly window cannot change the scores
                    # inside it: cut them to halve the work.
                    r[0].boxes = {f: b for f, b in r[0].boxes.items() if f <= r[1][-1]}
                    injected[kind].append(r)

    columns = {}
    do_int, do_beh = args.only in (None, "int"), args.only in (None, "beh")
    int_s = InteractionScorer.from_checkpoint(args.interaction) if do_int else None
    beh_s = BehaviorScorer.from_checkpoint(args.behavior) if do_beh else None
    cal_unscaled = beh_s.meta.get("calibration_unscaled") if do_beh else None

    def run_int(scorer, cs):
        return {k: v.columns["int"] for k, v in score_track_clips("interaction", scorer, cs, 10.0).items()}

    def run_beh(scorer, cs):
        m = score_modes(scorer, cs, 10.0, None)
        return {mode: {k: v.columns["beh"] for k, v in d.items()} for mode, d in m.items()}

    variants = {kind: {c.name: c for c, _, _ in lst} for kind, lst in injected.items()}
    if do_int:
        torch.manual_seed(0)
        int_rand = InteractionScorer(GRUAE(int_s.config), int_s.calibration)
        res_int = {"normal": run_int(int_s, clips), **{k: run_int(int_s, v) for k, v in variants.items()}}
        res_int_r = {"normal": run_int(int_rand, clips), **{k: run_int(int_rand, v) for k, v in variants.items()}}
        columns["int"] = (int_s.calibration["int"], {"trained": res_int, "untrained": res_int_r}, None)
    if do_beh:
        # an untrained model with the velocity prior is constant-velocity extrapolation (zero last layer)
        torch.manual_seed(0)
        beh_rand = BehaviorScorer(BehaviorModel(copy.deepcopy(beh_s.config)), beh_s.calibration)
        res_beh = {"normal": run_beh(beh_s, clips), **{k: run_beh(beh_s, v) for k, v in variants.items()}}
        res_beh_r = {"normal": run_beh(beh_rand, clips), **{k: run_beh(beh_rand, v) for k, v in variants.items()}}
        columns["beh"] = (beh_s.calibration["beh"], {"trained": {k: v["scaled"] for k, v in res_beh.items()},
                                                     "untrained": {k: v["scaled"] for k, v in res_beh_r.items()},
                                                     "trained_unscaled": {k: v["unscaled"] for k, v in res_beh.items()}},
                          cal_unscaled)

    cal0 = (int_s or beh_s).calibration  # the fusion's low-pass settings (every fused checkpoint carries the same)

    def lp(x):
        return smooth_clip(x, cal0.model_rate_hz, cal0.cutoff_hz, cal0.lowpass_order, cal0.lowpass_start)

    report: dict = {"held_out": sorted(clips), "n_frames": {k: int(len(v.frame_range())) for k, v in clips.items()},
                    "variants": {k: len(v) for k, v in injected.items()}, "false_alarms": {}, "auc": {},
                    "command": " ".join(["python", *sys.argv]), "swerve_amplitude_widths": args.swerve_amplitude}
    for ex, (cal, runs, _) in columns.items():
        normal = runs["trained"]["normal"]
        raw = np.concatenate(list(normal.values()))
        smooth = np.concatenate([lp(v) for v in normal.values()])
        ok = np.isfinite(raw)
        report["false_alarms"][ex] = {
            "tau": cal.threshold, "alpha": cal.alpha, "frames": int(ok.sum()),
            "lowpassed_above_tau": float(np.mean(smooth[ok] > cal.threshold)),
            "raw_above_tau": float(np.mean(raw[ok] > cal.threshold)),
            "per_clip_lowpassed": {k: float(np.nanmean(np.where(np.isfinite(v), lp(v) > cal.threshold, np.nan)))
                                   for k, v in normal.items()}}
        for model, r in runs.items():
            neg_raw = np.concatenate(list(r["normal"].values()))
            neg_lp = np.concatenate([lp(v) for v in r["normal"].values()])
            for kind, lst in injected.items():
                if not lst:
                    continue
                pos_raw, pos_lp = [], []
                for c, frames, _ in lst:
                    v = r[kind][c.name]
                    idx = [f - c.first_frame for f in frames]
                    pos_raw.append(v[idx])
                    pos_lp.append(lp(v)[idx])
                report["auc"][f"{ex}/{model}/{kind}"] = {
                    "raw": auc(neg_raw, np.concatenate(pos_raw)), "lowpassed": auc(neg_lp, np.concatenate(pos_lp)),
                    "positives": int(sum(len(p) for p in pos_raw)), "negatives": int(np.isfinite(neg_raw).sum())}
    if cal_unscaled:
        from xen_core.scores.calibration import Calibration

        cu = Calibration.from_dict(cal_unscaled)["beh"]
        normal = columns["beh"][1]["trained_unscaled"]["normal"]
        smooth = np.concatenate([lp(v) for v in normal.values()])
        raw = np.concatenate(list(normal.values()))
        ok = np.isfinite(raw)
        report["false_alarms"]["beh_unscaled"] = {"tau": cu.threshold, "frames": int(ok.sum()),
                                                  "lowpassed_above_tau": float(np.mean(smooth[ok] > cu.threshold)),
                                                  "raw_above_tau": float(np.mean(raw[ok] > cu.threshold))}
    # Unit-level diagnostic: does the injected pair / object itself score higher than normal pairs / objects?
    # (s_int and s_beh average over all queued pairs / tracked objects, which dilutes one anomalous unit.)
    report["unit_auc"] = unit_level(int_s, beh_s, clips, injected) if any(injected.values()) else {}
    report["seconds"] = time.time() - t0

    print(f"held-out clips {', '.join(report['held_out'])}; variants {report['variants']}")
    print("\n| expert | tau | frames | low-passed > tau | raw > tau |\n|---|---|---|---|---|")
    for ex, fa in report["false_alarms"].items():
        print(f"| {ex} | {fa['tau']:.4g} | {fa['frames']} | {100 * fa['lowpassed_above_tau']:.1f}% "
              f"| {100 * fa['raw_above_tau']:.1f}% |")
    print("\n| expert/model/anomaly | AUC raw | AUC low-passed | positives | negatives |\n|---|---|---|---|---|")
    for k, a in report["auc"].items():
        print(f"| {k} | {a['raw']:.3f} | {a['lowpassed']:.3f} | {a['positives']} | {a['negatives']} |")
    print("\nunit level (injected pair / object vs all normal pairs / objects, raw):")
    for k, a in report["unit_auc"].items():
        print(f"| {k} | {a['auc']:.3f} | {a['positives']} | {a['negatives']} |")
    if args.output:
        args.output.parent.mkdir(parents=True, exist_ok=True)
        args.output.write_text(json.dumps(report, indent=2) + "\n")
        print(f"\nwrote {args.output} ({report['seconds']:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
