"""``xen evaluate``: the paper's tables (realistic protocol) on a DoTA folder or a folder of clips."""
from __future__ import annotations

import argparse
import contextlib
import os
import time
from pathlib import Path

from xen_core.errors import XenError

def add_parser(sub: argparse._SubParsersAction) -> None:
    from xen_core.cli import add_command

    p = add_command(
        sub, "evaluate", help="score a data set with every expert, fuse each variant, write the report",
        description="Score every clip with the scene, interaction and behavior experts (at the model rate, as the\n"
                    "ROS nodes do), fuse each variant (S, SI, SIB) with each start mode, and write report.md and\n"
                    "report.json (paper Tables 2, 3 and 4: overall, ego / non-ego, per category; AUC and F1 under\n"
                    "the realistic protocol), scores.csv, and one PNG per clip.\n\n"
                    "formats:\n"
                    "  dota   ROOT/metadata_<split>.json, ROOT/<split>_split.txt, ROOT/frames/<clip>/images/%06d.jpg,\n"
                    "         optional ROOT/tracks/<clip>.csv from your own detector + tracker\n"
                    "  clips  ROOT/<clip>/ with frames or one video, optional tracks.csv, and labels.csv or\n"
                    "         meta.json {anomaly_start, anomaly_end (exclusive), fps, category}\n\n"
                    "examples:\n"
                    "  xen evaluate --dataset ../shared/data/dad --format clips -o out/eval-dad\n"
                    "  xen evaluate --dataset /data/DoTA --format dota --split val -o out/eval-dota")
    p.add_argument("--dataset", required=True, help="the data set folder")
    p.add_argument("--format", choices=("dota", "clips"), required=True, help="data set layout")
    p.add_argument("--split", default="val", help="DoTA split to evaluate")
    p.add_argument("--fps", type=float, default=None, help="frame rate of 'clips' frame folders (default 20, DAD)")
    p.add_argument("--checkpoints", default=None,
                   help="folder with the checkpoints named as in the expert registry (scene.pt, interaction.pt, ...; "
                        "missing ones: the shipped defaults)")
    p.add_argument("--variants", default="S,SI,SIB",
                   help="rows to report: Xen variants S, SI, SIB and any baselines conv_ae, anopred, fol, fol_ensemble "
                        "and cues looming, egomotion")
    p.add_argument("--start", default="all,immediate", help="start modes to report (all, immediate)")
    p.add_argument("--limit", type=int, default=None, help="evaluate only the first N clips")
    p.add_argument("--tracks", choices=("auto", "given"), default="auto",
                   help="auto: a clip without tracks gets them from the track front-end (xen track), cached in "
                        "OUTPUT/tracks/; given: only the tracks found with the clips")
    from xen_core.fusion.operating_point import OPTION_HELP

    p.add_argument("--operating-point", default="shipped", metavar="PATH|shipped|paper", help=OPTION_HELP)
    p.add_argument("-o", "--output", required=True, help="report folder")
    from xen_core.cli.options import add_progress

    add_progress(p)
    p.add_argument("--threads", type=int, default=None,
                   help="intra-op threads of the serial scoring (default: one per core). Scores may depend on it in "
                        "their last float32 bits; --threads K equals --workers N --worker-threads K bit for bit, and "
                        "on the 2-core target --threads 2 equals --threads 1 (docs/scale.md)")
    add_scale_arguments(p, resume=True)
    p.add_argument("--cross-validate", choices=("camera",), default=None,
                   help="camera: also write the camera-grouped cross-validation (crossval.md: each clip scored "
                        "with normalisation, cut-off and τ fitted on the other cameras' clips; needs each clip's "
                        "meta.json 'camera'); the fold work runs on the --workers pool")
    from xen_core.cli.crossval import add_crossval_arguments

    add_crossval_arguments(p)
    p.set_defaults(func=run)


def add_scale_arguments(p: argparse.ArgumentParser, resume: bool) -> None:
    """``--workers``, ``--worker-threads``, ``--ray-address`` (and ``--resume``): docs/scale.md."""
    p.add_argument("--workers", type=int, default=None,
                   help="score clips in parallel on N Ray actors, each loading the checkpoints once (needs the "
                        "'xen[scale]' extra); default: one after another in this process")
    p.add_argument("--worker-threads", type=int, default=None,
                   help="intra-op threads per worker (default 1: give one worker per core, --workers $(nproc))")
    p.add_argument("--ray-address", default=None,
                   help="join this Ray cluster (HOST:PORT of 'ray start --head', or auto) instead of starting "
                        "a local one")
    if resume:
        p.add_argument("--resume", action="store_true",
                       help="score only the clips whose OUTPUT/clips/<clip>.csv is missing or stale (other "
                            "checkpoints); the others are read back")


def run(args: argparse.Namespace) -> int:
    from xen_core.eval.datasets import load_clips, load_dota
    from xen_core.eval.evaluate import write_report
    from xen_core.fusion.kalman import START_MODES

    from xen_core.experts import baselines as registry_baselines, cue_experts, fused_experts, references
    from xen_core.fusion.kalman import VARIANTS

    rows = [v.strip() for v in args.variants.split(",") if v.strip()]
    variants = [v.upper() for v in rows if v.upper() in VARIANTS]
    base = [v.lower().replace("-", "_") for v in rows if v.upper() not in VARIANTS]
    baselines = [s.name for s in registry_baselines() + cue_experts()]
    bad = [b for b in base if b not in baselines]
    if bad or not variants:
        raise XenError(f"--variants: unknown {','.join(bad) or '(no Xen variant)'}; give at least one of "
                       f"{','.join(VARIANTS)} and any of {','.join(baselines)}")
    starts = [s.strip() for s in args.start.split(",") if s.strip()]
    bad = [s for s in starts if s not in START_MODES]
    if bad or not starts:
        raise XenError(f"--start takes a list of {','.join(START_MODES)}, got {args.start!r}")
    if args.checkpoints is not None and not Path(args.checkpoints).is_dir():
        raise XenError(f"{args.checkpoints}: no such checkpoint folder")
    from xen_core.fusion.operating_point import from_option

    op = from_option(args.operating_point)  # read before any scoring: a bad file fails here
    clips = load_dota(args.dataset, args.split) if args.format == "dota" else load_clips(args.dataset, args.fps)
    if args.limit:
        clips = clips[: args.limit]
    auto, t = None, time.perf_counter()
    if args.tracks == "auto":
        from xen_core.eval.datasets import add_auto_tracks, defer_auto_tracks

        def say(message: str) -> None:
            print(f"xen evaluate: {message}")

        if args.workers:  # the front-end runs on the worker that scores the clip
            auto = defer_auto_tracks(clips, Path(args.output) / "tracks", say=say)
        else:
            add_auto_tracks(clips, Path(args.output) / "tracks", say=say)
    tracks_s = time.perf_counter() - t
    names = [s.name for s in fused_experts()] + base + [s.name for s in references()]
    # with --workers, one pool of actors scores the clips and then draws the per-clip plots of the report
    t0 = time.perf_counter()
    with (worker_pool(names, args) if args.workers else contextlib.nullcontext()) as pool:
        t1 = time.perf_counter()
        run = score_dataset(clips, names, args, Path(args.output) / "clips", desc="evaluate", pool=pool,
                            progress=not args.no_progress, auto_tracks=auto)
        t2 = time.perf_counter()
        raw, dt, n_frames, cal = run.scores, run.seconds, run.frames_scored, run.calibration
        if not raw:
            raise XenError(f"no clip could be scored ({len(run.failed)} failed)")
        labels = {c.name: c.labels for c in clips if c.name in raw}
        report = write_report(Path(args.output), raw, labels, cal, variants, starts, operating_point=op,
                              title=f"xen evaluation: {Path(args.dataset).name} ({args.format})",
                              fps={c.name: c.fps for c in clips}, map_fn=pool.map if pool else None)
        if args.cross_validate:
            from xen_core.cli.crossval import config_from_args, write

            config = config_from_args(args)
            write(Path(args.output), raw, [c for c in clips if c.name in raw], config, config.select_on,
                  map_fn=pool.map if pool else None)
            md = Path(args.output) / "report.md"  # the held-out rows first: they are the headline
            md.write_text((Path(args.output) / "crossval.md").read_text() + "\n---\n\n## Under the shipped "
                          "calibration and operating point (not cross-validated)\n\n" + md.read_text())
        t3 = time.perf_counter()
    t4 = time.perf_counter()
    report["timing"] = {"frames_scored": n_frames, "seconds": dt, "seconds_per_1000_frames": 1000 * dt / max(n_frames, 1),
                        "workers": args.workers or 0,
                        "worker_threads": run.worker_threads, "clips_scored": len(run.scored), "clips_read_back": len(run.cached),
                        # where the wall time went (docs/scale.md): Ray's start and stop are 0 without --workers;
                        # "tracks": the front-end in this process before the scoring (with --workers it runs in
                        # the scoring, per clip: "clips")
                        "phases_s": {"tracks": tracks_s, "workers_start": t1 - t0 if pool else 0.0,
                                     "load_scorers": run.load_seconds, "scoring": t2 - t1 - run.load_seconds,
                                     "report": t3 - t2, "workers_stop": t4 - t3 if pool else 0.0},
                        "nodes": run.nodes(), "clips": run.clips}
    report["failed_clips"] = run.failed
    import json

    (Path(args.output) / "report.json").write_text(json.dumps(report, indent=2) + "\n")
    print((Path(args.output) / "report.md").read_text())
    print(f"scored {n_frames} frames of {len(run.scored)} clip(s) in {dt:.1f} s "
          f"({1000 * dt / max(n_frames, 1):.0f} s per 1000 frames)"
          + (f", {len(run.cached)} read back" if run.cached else "") + f"; wrote {args.output}")
    for name, err in run.failed.items():
        print(f"xen evaluate: clip {name} failed: {err}")
    return 1 if run.failed else 0


def worker_pool(names, args: argparse.Namespace, most: int | None = None):
    """The :class:`xen_core.eval.parallel.WorkerPool` of ``--workers`` (not started; at most ``most`` actors):
    actors loading the scorers ``names`` from ``--checkpoints`` with ``--worker-threads`` each, on
    ``--ray-address`` or locally."""
    import functools

    from xen_core.eval.parallel import DEFAULT_WORKER_THREADS, WorkerPool
    from xen_core.experts.offline import load_scorers

    check_workers(args)
    threads = args.worker_threads or DEFAULT_WORKER_THREADS
    ckpts = str(Path(args.checkpoints).resolve()) if args.checkpoints is not None else None
    workers = args.workers if most is None else min(args.workers, max(1, most))
    return WorkerPool(functools.partial(load_scorers, names, ckpts, threads=threads), workers, args.ray_address,
                      threads)


def check_workers(args: argparse.Namespace) -> None:
    """``--workers`` >= 1, and ``--ray-address`` / ``--worker-threads`` only with it."""
    if args.workers is not None and args.workers < 1:
        raise XenError(f"--workers must be >= 1, got {args.workers}")
    if (args.ray_address or args.worker_threads) and not args.workers:
        raise XenError("--ray-address and --worker-threads go with --workers N")


def score_dataset(clips, names, args: argparse.Namespace, store_dir: Path | None, desc: str,
                  experts_of=None, progress: bool = True, pool=None, auto_tracks=None):
    """Score ``clips`` with the scorers ``names`` serially (as before) or on ``args.workers`` Ray actors
    (:func:`xen_core.eval.parallel.score_clips`); each clip's scores go to ``store_dir/<clip>.csv``;
    ``auto_tracks``: ``{clip: model_rate_hz}`` whose front-end tracks the scoring process makes first
    (:func:`xen_core.eval.datasets.defer_auto_tracks`)."""
    from xen_core.eval.clip_cache import ClipStore, checkpoint_stamp
    from xen_core.eval.parallel import score_clips
    from xen_core.experts.offline import load_scorers

    check_workers(args)
    store = ClipStore(store_dir, checkpoint_stamp(names, args.checkpoints)) if store_dir is not None else None
    common = dict(store=store, resume=getattr(args, "resume", False), experts_of=experts_of, progress=progress,
                  desc=desc, auto_tracks=auto_tracks)
    if not args.workers:
        t = time.perf_counter()  # torch's import (set_threads) and the checkpoints
        threads = (getattr(args, "threads", None) or os.cpu_count() or 1) if args.command == "evaluate" else None
        if threads:
            from xen_core.cli import set_threads

            set_threads(threads)
        scorers = load_scorers(names, args.checkpoints, **({"threads": threads} if threads else {}))
        loading = time.perf_counter() - t
        run = score_clips(clips, scorers=scorers, **common)
        run.load_seconds += loading
        return run
    if pool is not None:
        return score_clips(clips, pool=pool, **common)
    with worker_pool(names, args, most=len(clips)) as own:  # no more actors than clips
        return score_clips(clips, pool=own, **common)
