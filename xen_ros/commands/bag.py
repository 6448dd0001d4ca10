"""``xen bag``: make, play, record and convert ROS 2 bags (sqlite3 or mcap) with the rosbags library."""
from __future__ import annotations

import argparse
import sys


RECORD_DESCRIPTION = """\
Record raw messages of the topics until Ctrl-C or SIGTERM (or --duration);
the bag is closed cleanly, the message count printed, and the exit status is 0.

example:
  xen bag record -o out_bag /anomaly_score /anomaly_alarm /xen/fusion/state \\
      /xen/scene/scores /xen/interaction/scores /xen/behavior/scores"""


TO_CSV_DESCRIPTION = """\
Write the expert scores recorded in a bag as the scores CSV
(clip,frame,ffp,str,int,beh) and the fusion states as the fused CSV of
'xen fuse' (clip,frame,score,threshold,alarm,x_<expert>...). Each CSV is
written when the bag holds its topics; a note names what was missing.
frame = first_frame + round((stamp - start) * fps), from the options, else the
metadata of --like (the from-video bag), else 10 Hz, 1, 0 s.

example:
  xen bag to-csv out_bag --like clip_bag -o scores.csv --fused fused.csv"""


def add_parser(sub: argparse._SubParsersAction) -> None:
    from xen_core.cli import add_command
    from xen_ros.tools.bag_common import BOX_TYPES, DEFAULT_TOPICS, STORAGES

    p = add_command(sub, "bag", help="make, play, record and convert ROS 2 bags",
                    description="ROS 2 bags without rosbag2: the pure-Python rosbags library (sqlite3, mcap).")
    bsub = p.add_subparsers(dest="bag_command", metavar="SUBCOMMAND", required=True)

    v = add_command(bsub, "from-video", help="write a bag from a video or frame folder",
                     description="Turn a dashcam clip (video or frame folder) and optional tracks into a bag of\n"
                                 "sensor_msgs/Image (+ CameraInfo) and box clouds (sensor_msgs/PointCloud2).\n"
                                 "Stamps are START + (frame - first frame) / fps.\n\n"
                                 "example:\n  xen bag from-video clip.mp4 --tracks tracks.csv -o clip_bag")
    v.add_argument("source", metavar="VIDEO|FRAMES_DIR", help="video file or frame folder (PATH[@FPS][:FIRST-LAST])")
    v.add_argument("--tracks", default=None, help="tracks file of the clip (MOT-style csv, kitti or dota)")
    v.add_argument("--tracks-format", default="csv", choices=["csv", "kitti", "dota"], help="format of --tracks")
    v.add_argument("--fps", type=float, default=10.0, help="frame rate of a frame folder (a video's own rate wins)")
    v.add_argument("--rate", type=float, default=None, help="subsample the bag to this rate (default: every frame)")
    v.add_argument("--start", type=float, default=0.0, help="stamp (s) of the first frame")
    v.add_argument("--image-topic", default=DEFAULT_TOPICS["image"], help="camera topic")
    v.add_argument("--info-topic", default=DEFAULT_TOPICS["info"], help="CameraInfo topic")
    v.add_argument("--boxes-topic", default=DEFAULT_TOPICS["boxes"], help="box cloud topic")
    v.add_argument("--compressed", action="store_true", help="write JPEG CompressedImage on <image-topic>/compressed")
    v.add_argument("--encoding", default="rgb8", choices=["rgb8", "bgr8", "mono8"], help="raw image encoding")
    v.add_argument("--storage", default="mcap", choices=STORAGES, help="bag storage format")
    v.add_argument("-o", "--output", required=True, help="bag folder to create (any name, e.g. run or run.bag)")
    v.set_defaults(func=run_from_video)

    pl = add_command(bsub, "play", help="publish a bag at its timing",
                      description="Publish a bag at its recorded timing (scaled by --rate), optionally with\n"
                                  "/clock. Types come from the bag's own definitions: vision_msgs detections are\n"
                                  "published as the box cloud when vision_msgs is not installed.\n\n"
                                  "example:\n  xen bag play clip_bag --clock --rate 0.5")
    pl.add_argument("bag", help="bag folder (or .mcap / .db3 file)")
    pl.add_argument("--rate", type=float, default=1.0, help="speed factor")
    pl.add_argument("--clock", action="store_true", help="publish /clock from the bag time (for use_sim_time)")
    pl.add_argument("--loop", action="store_true", help="start again at the end")
    pl.add_argument("--loops", type=int, default=None, help="with --loop: stop after this many passes")
    pl.add_argument("--topics", nargs="+", default=None, help="only these topics")
    pl.add_argument("--delay", type=float, default=0.5, help="seconds to wait before the first message (discovery)")
    pl.add_argument("--wait-for-subscribers", type=float, default=0.0, metavar="SEC",
                    help="wait up to SEC seconds until every topic has all its subscribers (at least one, at "
                         "least --subscribers, at least those the ROS graph knows; with --lockstep after every "
                         "expert is up)")
    pl.add_argument("--subscribers", nargs="+", default=[], metavar="TOPIC=N",
                    help="with --wait-for-subscribers: subscribers expected on TOPIC (e.g. tracks=2: the "
                         "interaction and behavior experts)")
    pl.add_argument("--qos-depth", type=int, default=100, help="history depth of the reliable publishers")
    pl.add_argument("--boxes-type", choices=BOX_TYPES, default="pointcloud2",
                    help="publish box topics as the box cloud (vision_msgs detections are converted) or keep "
                         "vision_msgs detections as they are")
    pl.add_argument("--lockstep", action="store_true",
                    help="publish the next frame (and advance /clock) only when the fusion has fused the previous "
                         "model-rate frame: a deterministic replay on any machine speed (--rate is unused)")
    pl.add_argument("--lockstep-timeout", type=float, default=10.0, metavar="SEC",
                    help="with --lockstep: seconds to wait for one fused frame before going on (counted)")
    pl.add_argument("--lockstep-experts", default=None, metavar="NAMES",
                    help="with --lockstep: experts to wait for before the first frame (default: all of the ensemble)")
    pl.add_argument("--no-progress", action="store_true", help="no progress bar")
    pl.set_defaults(func=run_play)

    r = add_command(bsub, "record", help="record topics until Ctrl-C", description=RECORD_DESCRIPTION)
    r.add_argument("topics", nargs="+", metavar="TOPIC", help="topics to record")
    r.add_argument("-o", "--output", required=True, help="bag folder to create")
    r.add_argument("--storage", default="mcap", choices=STORAGES, help="bag storage format")
    r.add_argument("--duration", type=float, default=None, help="stop after this many seconds")
    r.add_argument("--use-sim-time", action="store_true", help="log times from /clock instead of the system clock")
    r.set_defaults(func=run_record)

    i = add_command(bsub, "info", help="what a bag holds: topics, counts, time span",
                     description="Print a bag's storage, time span, message count and rate per topic, the\n"
                                 "camera size (first CameraInfo) and the metadata 'xen bag from-video' wrote.\n\n"
                                 "example:\n  xen bag info clip_bag")
    i.add_argument("bag", help="bag folder (or .mcap / .db3 file)")
    i.add_argument("--json", action="store_true", help="print it as JSON")
    i.set_defaults(func=run_info)

    c = add_command(bsub, "to-csv", help="recorded scores -> scores / fused CSV", description=TO_CSV_DESCRIPTION)
    c.add_argument("bag", help="recorded bag")
    c.add_argument("-o", "--output", default=None, help="scores CSV to write")
    c.add_argument("--fused", default=None, help="fused CSV to write")
    c.add_argument("--like", default=None, help="bag written by 'xen bag from-video' (frame numbering, clip name)")
    c.add_argument("--fps", type=float, default=None, help="frame rate for the stamp -> frame mapping")
    c.add_argument("--first-frame", type=int, default=None, help="frame number of stamp START")
    c.add_argument("--start", type=float, default=None, help="stamp (s) of the first frame")
    c.add_argument("--clip", default=None, help="clip name")
    c.set_defaults(func=run_to_csv)


def run_from_video(args: argparse.Namespace) -> int:
    from xen_ros.tools.bag import from_video

    s = from_video(args.source, args.output, args.tracks, args.tracks_format, args.fps, args.rate, args.start,
                   args.image_topic, args.info_topic, args.boxes_topic,
                   "compressed" if args.compressed else "raw", args.encoding, storage=args.storage)
    print(f"wrote {args.output}: {s['frames']} frames {s['size'][0]}x{s['size'][1]} at {s['fps']:g} fps "
          f"(first frame {s['first_frame']}), {s['boxes']} boxes; topics {', '.join(s['topics'])}")
    return 0


def parse_subscribers(items: list[str]) -> dict[str, int]:
    """``["tracks=2", ...]`` -> ``{"tracks": 2}``; a clear error on a malformed item."""
    from xen_core.errors import XenError

    out: dict[str, int] = {}
    for item in items:
        topic, sep, n = item.rpartition("=")
        try:
            count = int(n)
        except ValueError:
            count = -1
        if not sep or not topic or count < 1:
            raise XenError(f"--subscribers: expected TOPIC=N with N >= 1, got {item!r}")
        out[topic] = count
    return out


def run_play(args: argparse.Namespace) -> int:
    from xen_ros.tools.bag import play

    n = play(args.bag, args.rate, args.clock, args.loop, args.topics, args.delay, args.wait_for_subscribers,
             qos_depth=args.qos_depth, progress=not args.no_progress, loops=args.loops, boxes_type=args.boxes_type,
             lockstep=args.lockstep, lockstep_timeout=args.lockstep_timeout, lockstep_experts=args.lockstep_experts,
             subscribers=parse_subscribers(args.subscribers))
    print(f"published {n} messages", file=sys.stderr)
    return 0


def run_record(args: argparse.Namespace) -> int:
    from xen_ros.tools.bag import record

    record(args.output, args.topics, args.storage, args.duration, args.use_sim_time)
    return 0


def run_to_csv(args: argparse.Namespace) -> int:
    from xen_core.errors import XenError
    from xen_ros.tools.bag import to_csv

    if args.output is None and args.fused is None:
        raise XenError("give -o scores.csv and/or --fused fused.csv")
    r = to_csv(args.bag, args.output, args.fused, args.fps, args.first_frame, args.start, args.clip, args.like)
    wrote = []
    if args.output and r["score_frames"]:
        wrote.append(f"{r['score_frames']} score rows to {args.output}")
    if args.fused and r["fused_frames"]:
        wrote.append(f"{r['fused_frames']} fused rows to {args.fused}")
    print("wrote " + ", ".join(wrote))
    for note in r["missing"]:
        print(f"xen bag to-csv: note: {note}", file=sys.stderr)
    return 0


def run_info(args: argparse.Namespace) -> int:
    import json

    from xen_ros.tools.bag import bag_info

    info = bag_info(args.bag)
    if args.json:
        print(json.dumps(info, indent=1))
        return 0
    print(f"bag:       {info['path']} ({info['storage']})")
    print(f"duration:  {info['duration_s']:.3f} s (stamps {info['start_s']:.3f} .. {info['end_s']:.3f} s)")
    print(f"messages:  {info['messages']}")
    if info["camera"]:
        print(f"camera:    {info['camera'][0]}x{info['camera'][1]} (CameraInfo)")
    w = max([len(t["topic"]) for t in info["topics"]] + [5])
    print("topics:")
    for t in info["topics"]:
        rate = f"{t['rate_hz']:.2f} Hz" if t["rate_hz"] else "-"
        print(f"  {t['topic']:<{w}}  {t['count']:>7}  {rate:>10}  {t['type']}")
    if info["custom_data"]:
        print("metadata:")
    for k, v in sorted(info["custom_data"].items()):
        print(f"  {k}: {v}")
    return 0
