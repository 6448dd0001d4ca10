"""``xen demo``: a real clip through the whole graph, live, ending with a plot and a summary.

Steps: build a bag from the clip (images + tracked boxes), start the four
nodes (``xen run --use-sim-time``), replay the bag with ``/clock``, print a
live line per fused frame, then stop the graph cleanly, plot the fused score,
the experts' normalised scores and τ, and print a one-paragraph summary.

With no ``--clip`` it uses the clip bundled in the package: Udacity's
``solidWhiteRight`` (MIT), normal highway driving.
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time
from pathlib import Path

from xen_core import MODEL_RATE_HZ
from xen_core.errors import XenError
from xen_core.experts import FUSED_COLUMNS, FUSED_EXPERTS, alarm_columns, colours, parse_expert_names

from xen_core.inputs.bundled import DEMO_CLIP, DEMO_TRACKS
from xen_ros.tools.install import ros_env


def add_parser(sub: argparse._SubParsersAction) -> None:
    from xen_core.cli import add_command

    p = add_command(
        sub, "demo", help="replay a real clip through the ROS graph, live, then plot and summarise",
        description="Build a bag from a clip, start the scene, interaction, behavior and fusion nodes, replay the\n"
                    "bag with /clock, print the live score and alarm, and finish with a PNG plot and a summary.\n"
                    "Without --clip it uses the bundled Udacity clip (MIT, normal highway driving).\n\n"
                    "examples:\n"
                    "  xen demo\n"
                    "  xen demo --clip ../shared/data/dad/000478 --fps 20     # a real crash at frame 90")
    p.add_argument("--clip", default=None, help="video file or frame folder (default: the bundled clip)")
    p.add_argument("--tracks", default=None,
                   help="tracks CSV (frame,track_id,label,x1,y1,x2,y2,score; default: tracks.csv in the folder, "
                        "or <video stem>.tracks.csv beside the video; when there is none, or with 'auto', the "
                        "track front-end (xen track) makes them)")
    p.add_argument("--fps", type=float, default=None, help="frame rate of a frame folder (a video's own rate wins)")
    p.add_argument("--experts", default=",".join(FUSED_EXPERTS), help="expert nodes to run")
    p.add_argument("--rate", type=float, default=None,
                   help="replay at the bag's timing with this speed factor instead of in lockstep (on a machine "
                        "too slow for the graph the fusion then fuses without the late experts)")
    p.add_argument("--mark", type=int, default=None, help="frame to mark on the plot (e.g. 90 for DAD crashes)")
    p.add_argument("-o", "--output", default=None, help="output folder (default: ./xen-demo/<clip>)")
    p.add_argument("--startup", type=float, default=60.0, help="seconds to wait for the nodes to come up")
    p.add_argument("--video", action="store_true",
                   help="also write demo.mp4 beside demo.png: the overlay the graph publishes on xen/overlay "
                        "(xen run --overlay: boxes coloured by their anomaly contribution, score trace, tau, alarm)")
    p.set_defaults(func=run)


def _tracks_for(clip: Path, tracks: str | None) -> Path | None:
    if tracks == "auto":
        return None
    if tracks:
        if not Path(tracks).is_file():
            raise XenError(f"{tracks}: no such tracks file")
        return Path(tracks)
    cands = [clip / "tracks.csv"] if clip.is_dir() else [clip.with_suffix(".tracks.csv"), clip.parent / "tracks.csv"]
    return next((c for c in cands if c.is_file()), None)


def _xen(*args: str) -> list[str]:
    return [sys.executable, "-m", "xen_ros.cli", *args]


def run(args: argparse.Namespace) -> int:
    from xen_ros.tools.bag import from_video
    from xen_ros.tools.launcher import stop_group

    clip = Path(args.clip) if args.clip else DEMO_CLIP
    if not clip.exists():
        raise XenError(f"{clip}: no such clip (a video file or a frame folder)")
    tracks = _tracks_for(clip, args.tracks) if args.clip else DEMO_TRACKS
    name = clip.stem if clip.is_file() else clip.name
    out = Path(args.output or Path("xen-demo") / name)
    out.mkdir(parents=True, exist_ok=True)
    env = ros_env()
    os.environ.update({k: env[k] for k in ("ROS_AUTOMATIC_DISCOVERY_RANGE", "ROS_DOMAIN_ID", "ROS_LOG_DIR",
                                           "FASTRTPS_DEFAULT_PROFILES_FILE") if k in env})

    bag = out / "input_bag"
    if bag.exists():
        import shutil

        shutil.rmtree(bag)
    source = f"{clip}@{args.fps}" if args.fps else str(clip)
    if tracks is None and any("boxes" in s.inputs for s in parse_expert_names(args.experts)):
        from xen_core.inputs.track import track_source

        tracks = out / f"{name}.tracks.csv"
        print(f"[xen demo] no tracks for {clip}: running the track front-end (detector + tracker, xen track) "
              f"-> {tracks}")
        rows, _, n = track_source(source, tracks, args.fps, MODEL_RATE_HZ)
        print(f"[xen demo] {len(rows)} boxes, {len({r[1] for r in rows})} tracks on {n} frames")
    print(f"[xen demo] 1/4 building a bag from {clip}" + (f" with tracks {tracks}" if tracks else " (no tracks)"))
    # The bag holds the model-rate frames only: the nodes would drop the others anyway, and on a small CPU
    # the extra image traffic costs the scene expert its real-time budget.
    info = from_video(source, bag, tracks=str(tracks) if tracks else None, fps=args.fps, bag_rate_hz=MODEL_RATE_HZ,
                      progress=True)
    print(f"[xen demo] 2/4 starting the graph ({args.experts} + fusion)")
    log = open(out / "graph.log", "w")
    # The box experts normalise by the image size: give it to them, so that the first frames do not wait
    # for a CameraInfo message that may arrive after the first boxes.
    w, h = info["size"] if isinstance(info, dict) and info.get("size") else (0, 0)
    size_args = ["--ros-args", "-p", f"image_width:={w}", "-p", f"image_height:={h}"] if w and h else []
    video = out / "demo.mp4" if getattr(args, "video", False) else None
    graph = subprocess.Popen(_xen("run", "--use-sim-time", "--experts", args.experts,
                                  *(["--overlay"] if video else []), *size_args), env=env, stdout=log,
                             stderr=subprocess.STDOUT, start_new_session=True)
    writer = OverlayVideo(video, MODEL_RATE_HZ) if video else None
    try:
        rows = _watch_and_play(bag, env, graph, args.startup, args.rate, args.experts, writer)
    finally:
        stop_group(graph)
        log.close()
        if writer is not None:
            writer.close()
    if not rows:
        raise XenError(f"no fused score arrived; see {out / 'graph.log'}")
    fps = float((info.get("fps") if isinstance(info, dict) else None) or args.fps or MODEL_RATE_HZ)
    png = out / "demo.png"
    summary = summarise(rows, name, fps, png, args.mark, args.experts)
    (out / "summary.txt").write_text(summary + "\n")
    print()
    print(summary)
    print(f"[xen demo] plot: {png}   log: {out / 'graph.log'}")
    if writer is not None:
        print(f"[xen demo] video: {video} ({writer.frames} overlay frames)")
    return 0


class OverlayVideo:
    """``xen/overlay`` images -> an MP4 (OpenCV ``VideoWriter``, mp4v), opened at the first frame's size."""

    def __init__(self, path: Path, fps: float) -> None:
        self.path, self.fps = Path(path), float(fps)
        self.writer = None
        self.frames = 0

    def add(self, msg) -> None:
        import cv2

        from xen_ros.messages.images import image_to_rgb

        rgb = image_to_rgb(msg)
        if self.writer is None:
            self.writer = cv2.VideoWriter(str(self.path), cv2.VideoWriter_fourcc(*"mp4v"), self.fps,
                                          (rgb.shape[1], rgb.shape[0]))
            if not self.writer.isOpened():
                raise XenError(f"{self.path}: OpenCV cannot write an MP4 here (no mp4v encoder)")
        self.writer.write(cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
        self.frames += 1

    def close(self) -> None:
        if self.writer is not None:
            self.writer.release()
            self.writer = None


def _watch_and_play(bag: Path, env: dict[str, str], graph: subprocess.Popen, startup: float,
                    speed: float | None = None, experts: str = ",".join(FUSED_EXPERTS),
                    video: "OverlayVideo | None" = None) -> list[dict]:
    """Subscribe to the fusion outputs, replay the bag with /clock, and collect one row per fused frame.

    ``speed`` None replays in lockstep (``xen bag play --lockstep``): every expert scores every frame before the
    next is published, so the run is deterministic and equals the offline scores on any machine.
    """
    import rclpy
    from rclpy.parameter import Parameter
    from rclpy.qos import QoSDurabilityPolicy, QoSProfile, QoSReliabilityPolicy
    from std_msgs.msg import Bool, Float32

    from xen_ros.messages.diagnostics import msg_to_fusion_state

    rclpy.init()
    node = rclpy.create_node("xen_demo_monitor", parameter_overrides=[Parameter("use_sim_time", value=True)])
    rows: list[dict] = []
    last = {"score": None, "alarm": False}
    from diagnostic_msgs.msg import DiagnosticArray

    def on_state(msg):
        stamp, st = msg_to_fusion_state(msg)
        if not st.get("fused", True):  # a watchdog heartbeat (fusion blind), not a frame
            return
        st["stamp_ns"] = stamp
        rows.append(st)
        flag = "ALARM" if st.get("alarm") else "ok   "
        print(f"\r[xen demo] t={stamp / 1e9:7.2f}s  score={st.get('score', float('nan')):+7.3f}  "
              f"tau={st.get('threshold', float('nan')):+6.3f}  {flag}  frames={len(rows):4d}", end="", flush=True)

    node.create_subscription(DiagnosticArray, "xen/fusion/state", on_state, 100)
    if video is not None:
        from sensor_msgs.msg import Image

        node.create_subscription(Image, "xen/overlay", video.add,
                                 QoSProfile(depth=100, reliability=QoSReliabilityPolicy.RELIABLE))
    node.create_subscription(Float32, "anomaly_score", lambda m: last.__setitem__("score", m.data), 100)
    node.create_subscription(Bool, "anomaly_alarm", lambda m: last.__setitem__("alarm", m.data),
                             QoSProfile(depth=10, reliability=QoSReliabilityPolicy.RELIABLE,
                                        durability=QoSDurabilityPolicy.TRANSIENT_LOCAL))
    try:
        # Wait until the fusion node is up (it subscribes to the expert score topics).
        t0 = time.monotonic()
        while time.monotonic() - t0 < startup:
            if graph.poll() is not None:
                raise XenError("the graph exited during start-up; see graph.log")
            names = {n for n, _ in node.get_node_names_and_namespaces()}
            if {"fusion"} <= names and len(names) >= 3 and (video is None or "overlay" in names):
                break
            rclpy.spin_once(node, timeout_sec=0.5)
        else:
            raise XenError(f"the nodes did not come up within {startup:.0f} s; see graph.log")
        if speed is None:
            print("[xen demo] 3/4 replaying the bag with /clock in lockstep (each frame once the previous is fused)")
            mode = ["--lockstep", "--lockstep-experts", experts, "--delay", "0.5"]
        else:
            print(f"[xen demo] 3/4 replaying the bag with /clock at {speed:g}x speed")
            mode = ["--rate", str(speed), "--delay", "2.0"]
        player = subprocess.Popen(_xen("bag", "play", str(bag), "--clock", "--no-progress", *mode,
                                       "--wait-for-subscribers", "20"), env=env)
        while player.poll() is None:
            rclpy.spin_once(node, timeout_sec=0.1)
        # Let the last frames come through the bounded wait of the fusion node.
        t_end = time.monotonic() + 3.0
        while time.monotonic() < t_end:
            rclpy.spin_once(node, timeout_sec=0.1)
        if player.returncode:
            raise XenError(f"bag play failed with status {player.returncode}")
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    print()
    print("[xen demo] 4/4 done")
    return rows


def summarise(rows: list[dict], name: str, fps: float, png: Path, mark: int | None,
              experts: str = ",".join(FUSED_EXPERTS)) -> str:
    """Plot the run and return a one-paragraph summary."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    t = np.array([r["stamp_ns"] for r in rows]) / 1e9
    frames = np.round(t * fps).astype(int) + 1  # from-video stamps frame 1 at t = 0
    score = np.array([r.get("score", np.nan) for r in rows])
    tau = float(rows[-1].get("threshold", np.nan))
    alarm = np.array([bool(r.get("alarm")) for r in rows])
    fig, ax = plt.subplots(figsize=(9, 3.6), dpi=100)
    colors = colours()
    for e in FUSED_COLUMNS:
        c = colors[e]
        z = np.array([r.get(f"norm_{e}", np.nan) for r in rows], dtype=float)
        if np.isfinite(z).any():
            ax.plot(frames, z, lw=1, alpha=0.8, color=c, label=f"{e} (normalised)")
    ax.plot(frames, score, color="black", lw=2.2, label="Xen score (/anomaly_score)")
    ax.axhline(tau, color="red", ls="--", lw=1.2, label=f"τ = {tau:.2f}")
    if alarm.any():
        ax.fill_between(frames, ax.get_ylim()[0], ax.get_ylim()[1], where=alarm, color="red", alpha=0.1,
                        step="mid", label="alarm")
    if mark is not None:
        ax.axvline(mark, color="purple", lw=1.5, label=f"frame {mark}")
    ax.set_xlabel("frame")
    ax.set_ylabel("score (σ of normal data)")
    ax.set_title(f"xen demo: {name}")
    ax.legend(loc="upper left", fontsize=7, ncol=3)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(png)
    plt.close(fig)
    i = int(np.nanargmax(score))
    first = frames[np.argmax(alarm)] if alarm.any() else None

    columns = set(alarm_columns(parse_expert_names(experts)))  # what the fusion fuses
    expected = len(columns)
    has_all = [columns <= set(r.get("contributed", ())) for r in rows]
    full = sum(has_all)
    warm = has_all.index(True) if any(has_all) else len(rows)  # frames before every expert is ready
    fused = ",".join(c for c in alarm_columns(parse_expert_names(experts)))
    return (f"xen fused {len(rows)} frames of '{name}' at the 10 Hz model rate through the ROS graph; all "
            f"{expected} fused expert scores ({fused}) contributed to {full} of {len(rows)} fused frames "
            f"({full - sum(has_all[:warm])}"
            f" of {len(rows) - warm} once every expert was ready, after {warm} warm-up frame(s)). The score "
            f"peaked at {score[i]:+.2f} at frame {frames[i]} (threshold τ = {tau:+.2f}); the alarm was on for "
            f"{int(alarm.sum())} frame(s) ({100 * alarm.mean():.0f}%)"
            + (f", first at frame {first}" if first is not None else "")
            + (f"; frame {mark} is marked on the plot" if mark is not None else "") + ".")
