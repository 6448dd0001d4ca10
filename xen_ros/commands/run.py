"""``xen run``: start the whole graph (the experts of the registry and the fusion), one process each or one in all."""
from __future__ import annotations

import argparse


DESCRIPTION = """\
Start the expert nodes and the fusion node as separate processes with one params file.
Ctrl-C stops every node cleanly. A node that crashes is restarted after 1, 2, 4, ... s
(--restart-delay doubled each time) and given up after --max-restarts restarts in a row;
a node that ran --healthy-after seconds starts afresh. Exit status 2 (a configuration
error: bad checkpoint, bad parameter) is reported once and never restarted.
Sets FASTRTPS_DEFAULT_PROFILES_FILE to config/fastdds_shm.xml (32 MB shared memory for
camera images) unless you set it.

examples:
  xen run
  xen run --params my.yaml --experts scene,interaction --use-sim-time
  xen bag play my_bag --clock   # in another terminal"""


def add_parser(sub: argparse._SubParsersAction) -> None:
    from xen_core.cli import add_command

    p = add_command(sub, "run", help="run the xen ROS 2 graph (one process per node)", description=DESCRIPTION)
    p.add_argument("--params", default=None, help="params YAML (default: the shipped config/xen.yaml)")
    p.add_argument("--experts", default="scene,interaction,behavior",
                   help="expert nodes to start (comma-separated: scene, interaction, behavior)")
    p.add_argument("--fusion-columns", default=None,
                   help="score columns the fusion fuses (default: those of the started experts, e.g. ffp,str,int)")
    p.add_argument("--tracker", action="store_true",
                   help="also run the tracker node (detector + tracker: camera in, boxes on 'tracks' out), so a "
                        "camera topic alone drives the box experts")
    p.add_argument("--profile", default=None, metavar="NAME",
                   help="deployment profile: thread budgets and fusion timing for a target (edge2: 2-core CPU, "
                        "one sleeping intra-op thread per node, the fusion waits at most an expert's period); "
                        "merged over --params, changes no score (docs/ros.md, Profiles)")
    p.add_argument("--overlay", action="store_true",
                   help="also run the overlay node: xen/overlay (sensor_msgs/Image), the camera image with the boxes "
                        "coloured by their anomaly contribution, the score trace with tau and the alarm (rviz, "
                        "Foxglove: docs/foxglove_layout.json)")
    p.add_argument("--use-sim-time", action="store_true", help="every node follows /clock (bag replay)")
    p.add_argument("--single-process", action="store_true",
                   help="every node in this one process on one executor (same node names and topics; torch and "
                        "the runtime are loaded once; no restarts)")
    p.add_argument("--executor-threads", type=int, default=None, metavar="N",
                   help="with --single-process: callbacks running at once, at most one per node (each node's "
                        "frames stay in order; the networks release the GIL). 1: one single-threaded executor. "
                        "Default: the profile's (edge2: 2, with --tracker 3), else 1")
    p.add_argument("--managed", action="store_true",
                   help="leave the lifecycle nodes unconfigured (autostart:=false) for an external lifecycle "
                        "manager; by default every node configures and activates itself")
    p.add_argument("--no-restart", action="store_true", help="do not restart a node that dies")
    p.add_argument("--restart-delay", type=float, default=1.0,
                   help="seconds before the first restart of a crashed node (doubled for each further one)")
    p.add_argument("--max-restarts", type=int, default=5,
                   help="give up on a node after this many restarts in a row")
    p.add_argument("--max-backoff", type=float, default=60.0, help="longest wait before a restart (s)")
    p.add_argument("--healthy-after", type=float, default=30.0,
                   help="a node that ran this many seconds before crashing starts its back-off afresh")
    p.add_argument("--shutdown-timeout", type=float, default=20.0,
                   help="seconds to wait after Ctrl-C before forcing a node down")
    p.add_argument("--ros-args", dest="ros_args", nargs=argparse.REMAINDER, default=[],
                   help="extra --ros-args for every node (must come last), e.g. --ros-args -p qos_depth:=20 "
                        "(a plain -p NAME:=V reaches every node that has NAME, over the params file; "
                        "-p NODE:NAME:=V only that node)")
    p.set_defaults(func=run)


#: Options of the process launcher, with their defaults (refused with --single-process, which has no restarts).
LAUNCHER_OPTIONS = {"restart_delay": 1.0, "max_restarts": 5, "max_backoff": 60.0, "healthy_after": 30.0,
                    "shutdown_timeout": 20.0}


def check_options(args: argparse.Namespace) -> dict:
    """The launcher options (defaults filled in), each checked: one line naming the option when it is refused.

    Raises:
        XenError: A negative time, a launcher option given with ``--single-process``, or ``--executor-threads``
            out of range or without it.
    """
    from xen_core.errors import XenError

    given = {k: getattr(args, k) for k in LAUNCHER_OPTIONS if getattr(args, k, None) is not None
             and getattr(args, k) != LAUNCHER_OPTIONS[k]}  # (a value equal to the default changes nothing)
    if args.single_process:
        bad = [f"--{k.replace('_', '-')}" for k in given] + (["--no-restart"] if args.no_restart else [])
        if bad:
            raise XenError(f"{', '.join(bad)}: no effect with --single-process (one process, no restarts)")
    threads = getattr(args, "executor_threads", None)
    if threads is not None:
        from xen_ros.tools.profiles import MAX_EXECUTOR_THREADS

        if not args.single_process:
            raise XenError("--executor-threads: only with --single-process (one process per node has no shared "
                           "executor)")
        if not 1 <= threads <= MAX_EXECUTOR_THREADS:
            raise XenError(f"--executor-threads must be 1..{MAX_EXECUTOR_THREADS}, got {threads}")
    opts = {**LAUNCHER_OPTIONS, **given}
    for k in ("restart_delay", "max_backoff", "healthy_after", "shutdown_timeout"):
        if not opts[k] >= 0:
            raise XenError(f"--{k.replace('_', '-')} must be >= 0 seconds, got {opts[k]}")
    return opts


def run(args: argparse.Namespace) -> int:
    from xen_ros.tools.install import config_file
    from xen_ros.tools.launcher import Launcher, graph_commands, parse_expert_nodes

    opts = check_options(args)
    ros_args = list(args.ros_args)
    if args.use_sim_time:
        ros_args += ["-p", "use_sim_time:=true"]
    if args.managed:
        ros_args += ["-p", "autostart:=false"]
    params = args.params or config_file("xen.yaml")
    env = None
    executor_threads = args.executor_threads
    if args.profile:
        import os

        from xen_ros.tools.profiles import apply_profile

        env = dict(os.environ)
        params = apply_profile(params, args.profile, env)
        if executor_threads is None:
            from xen_ros.tools.profiles import get_profile

            executor_threads = get_profile(args.profile).threads_for(args.tracker)
        if args.single_process:  # this process runs the nodes: its pools are sized from here on
            for k, v in env.items():
                os.environ.setdefault(k, v)
        print(f"[xen run] profile {args.profile}: {params}", flush=True)
    experts = parse_expert_nodes(args.experts)
    if args.single_process:
        from xen_ros.tools.install import ensure_fastdds_profile
        from xen_ros.tools.single_process import run_single_process

        ensure_fastdds_profile()
        cmds = dict(graph_commands(params, experts, ros_args, args.fusion_columns, args.tracker, args.overlay))
        cmd = cmds["fusion"]
        scores = cmd[-1].split(":=", 1)[1]  # the checked fused columns (graph_commands puts them last)
        node_args = cmd[cmd.index("--ros-args") + 3:-2]  # without --params-file PARAMS and that -p
        return run_single_process(params, experts, node_args, scores, tracker=args.tracker, overlay=args.overlay,
                                  executor_threads=executor_threads or 1)
    launcher = Launcher(params, experts, ros_args,
                        restart=not args.no_restart, restart_delay=opts["restart_delay"],
                        max_restarts=opts["max_restarts"], shutdown_timeout=opts["shutdown_timeout"],
                        fusion_columns=args.fusion_columns, max_backoff=opts["max_backoff"],
                        healthy_after=opts["healthy_after"], tracker=args.tracker, overlay=args.overlay, env=env)
    return launcher.run()
