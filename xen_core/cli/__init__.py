"""The ROS-free half of the ``xen`` command line.

Each command lives in its own module of this package with two functions:
``add_parser(subparsers)`` registers the command and its ``--help`` text and
sets ``func``; the function takes the parsed ``argparse.Namespace`` and
returns an exit status. ``xen_ros.cli`` adds the ROS commands (``run``,
``bag``, ``demo``, ...) to the same parser.

Expert training and scoring are nested: ``xen train <expert>`` and
``xen score <expert>``, both built from the registry
(:data:`xen_core.experts.REGISTRY`): ``xen score`` is one generic command
(:mod:`xen_core.cli.score`), and each entry's ``cli`` module (``xen_core.cli.scene``,
``interaction``, ``behavior``, ``baselines``) provides ``add_train(subparsers)`` and
the hooks of its ``xen score`` flags.
"""
from __future__ import annotations

import argparse
import importlib
import sys
from typing import Callable, NoReturn, Sequence

from xen_core.errors import XenError

#: Top-level commands of xen_core, in ``--help`` order.
CORE_COMMANDS = ["calibrate", "calibration", "fuse", "metrics", "classify", "evaluate", "crossval", "track", "info"]


def set_threads(n: int) -> None:
    """``--threads``: torch intra-op threads (small recurrent models are fastest on one busy core)."""
    if n < 1:
        raise XenError(f"--threads must be >= 1, got {n}")
    import torch

    torch.set_num_threads(n)


def save_trained(ckpt, path: str, summary: str) -> None:
    """Write a trained checkpoint (:meth:`xen_core.checkpoint.Checkpoint.save`) and print the one line every
    ``xen train`` command ends with: ``wrote PATH: SUMMARY``, then the calibrated threshold (and mean, std) of
    each of its score columns."""
    ckpt.save(path)
    cal = ", ".join(f"tau_{c} = {e.threshold:.4g} (mean {e.mean:.4g}, std {e.std:.4g})"
                    for c, e in ckpt.calibration.columns.items())
    print(f"wrote {path}: {summary}" + (f", calibrated {cal}" if cal else ""))


class HelpFormatter(argparse.RawDescriptionHelpFormatter, argparse.ArgumentDefaultsHelpFormatter):
    """Keep the hand-written layout of descriptions and show defaults."""


def add_command(sub: argparse._SubParsersAction, name: str, **kwargs) -> argparse.ArgumentParser:
    """Register the (sub)command ``name`` with the xen help layout (:class:`HelpFormatter`): every ``xen``
    command and subcommand is added through here. ``kwargs`` go to ``add_parser`` (``help``, ``description``)."""
    return sub.add_parser(name, formatter_class=HelpFormatter, **kwargs)


def _import(name: str):
    try:
        return importlib.import_module(f"xen_core.cli.{name}")
    except ModuleNotFoundError as e:
        if e.name == f"xen_core.cli.{name}":
            return None  # command not implemented in this build
        raise


def register(sub: argparse._SubParsersAction) -> None:
    """Add the xen_core commands to a sub-parser set."""
    for name in CORE_COMMANDS:
        mod = _import(name)
        if mod is not None:
            mod.add_parser(sub)
    from xen_core.cli import score
    from xen_core.experts import REGISTRY

    train = add_command(sub, "train", help="train an expert on normal data",
                        description="Train an expert on normal data only. The checkpoint carries the "
                                    "weights, the model config and the calibration of its scores.")
    tsub = train.add_subparsers(dest="expert", metavar="EXPERT", required=True)
    for module in dict.fromkeys(s.cli for s in REGISTRY.values() if s.cli):  # each module once, registry order
        add_train = getattr(importlib.import_module(module), "add_train", None)
        if add_train is not None:
            add_train(tsub)
    score.register(sub)


def build_parser(extra: Sequence[Callable[[argparse._SubParsersAction], None]] = ()) -> argparse.ArgumentParser:
    """The ``xen`` parser with the core commands and any ``extra`` registrars."""
    parser = argparse.ArgumentParser(
        prog="xen",
        formatter_class=HelpFormatter,
        description="Xen expert ensemble: online anomaly detection for self-driving cars.\n"
                    "Run 'xen COMMAND --help' for the options of a command.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    register(sub)
    for reg in extra:
        reg(sub)
    return parser


def run(argv: Sequence[str] | None = None,
        extra: Sequence[Callable[[argparse._SubParsersAction], None]] = ()) -> int:
    """Parse ``argv`` and run the command; a :class:`XenError` becomes a one-line reason and status 2."""
    parser = build_parser(extra)
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except XenError as e:
        print(f"xen {args.command}: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"xen {args.command}: interrupted", file=sys.stderr)
        return 130


def run_script(main: Callable[[], int | None]) -> NoReturn:
    """Exit with the status of a script's ``main`` (``scripts/*.py``); a :class:`XenError` becomes the one line
    ``error: REASON`` on stderr and status 2, as in :func:`run`."""
    try:
        status = main()
    except XenError as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(2)
    sys.exit(status)


def main(argv: Sequence[str] | None = None) -> int:
    return run(argv)


if __name__ == "__main__":
    sys.exit(main())
