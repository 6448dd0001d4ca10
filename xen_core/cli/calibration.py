"""``xen calibration show``: the calibration carried by checkpoints, as calibration.json."""
from __future__ import annotations

import argparse
import json
from typing import TYPE_CHECKING

from xen_core.errors import XenError
from xen_core.experts import FUSED_EXPERTS

if TYPE_CHECKING:
    from xen_core.scores.calibration import Calibration

def add_parser(sub: argparse._SubParsersAction) -> None:
    from xen_core.cli import add_command

    p = add_command(sub, "calibration", help="show the calibration carried by checkpoints",
                    description="Work with the calibration that travels inside each checkpoint.")
    s = p.add_subparsers(dest="action", metavar="ACTION", required=True)
    show = add_command(
        s, "show", help="print (and optionally write) the merged calibration of checkpoints",
        description="Print the calibration (mean, std, threshold per expert score) carried by the named\n"
                    "checkpoints, or by the shipped defaults when none is named, and optionally write it as\n"
                    "calibration.json for 'xen fuse'.\n\nexample:\n  xen calibration show -o calibration.json")
    show.add_argument("checkpoints", nargs="*", help="checkpoint files (default: the shipped ones)")
    show.add_argument("-o", "--output", help="write the merged calibration JSON here")
    show.set_defaults(func=run)


def checkpoints_calibration(paths: list[str] | None = None) -> Calibration:
    """The merged calibration of checkpoints (default: every shipped default checkpoint)."""
    from xen_core.checkpoint import default_checkpoint_path, load_checkpoint
    from xen_core.scores.calibration import merged_calibration

    if not paths:
        paths = [str(default_checkpoint_path(e)) for e in FUSED_EXPERTS if default_checkpoint_path(e).is_file()]
        if not paths:
            raise XenError("no shipped checkpoint found; name checkpoint files")
    return merged_calibration(load_checkpoint(p).calibration for p in paths)


def run(args: argparse.Namespace) -> int:
    cal = checkpoints_calibration(args.checkpoints)
    print(json.dumps(cal.to_dict(), indent=2))
    if args.output:
        cal.save(args.output)
        print(f"wrote {args.output}")
    return 0
