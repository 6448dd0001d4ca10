"""The ``xen`` entry point: xen_core's commands plus the ROS ones.

Nothing here imports rclpy at module level, so the ROS-free commands work on
a machine without ROS.
"""
from __future__ import annotations

import argparse
import importlib
import sys
from typing import Sequence

from xen_core import cli as core_cli

#: Modules of xen_ros.commands that add ROS commands, in --help order.
ROS_COMMANDS = ["run", "bag", "demo", "bench"]


def register(sub: argparse._SubParsersAction) -> None:
    from xen_core.cli.calibrate import register_bag_reader
    from xen_ros.tools.bag_calibrate import scores_from_bags

    register_bag_reader(scores_from_bags)  # xen calibrate --bag (the core never imports ROS)
    for name in ROS_COMMANDS:
        try:
            mod = importlib.import_module(f"xen_ros.commands.{name}")
        except ModuleNotFoundError as e:
            if e.name == f"xen_ros.commands.{name}":
                continue
            raise
        mod.add_parser(sub)


def main(argv: Sequence[str] | None = None) -> int:
    return core_cli.run(argv, extra=[register])


if __name__ == "__main__":
    sys.exit(main())
