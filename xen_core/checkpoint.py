"""Checkpoints: weights that always travel with their config and calibration.

A checkpoint is one ``torch.save`` file holding a plain dict::

    {"format": "xen-checkpoint", "version": 1,
     "expert": "scene" | "interaction" | "behavior" | <baseline name>,
     "config": {...},          # everything needed to rebuild the model
     "state_dict": {...},      # torch tensors
     "calibration": {...},     # Calibration.to_dict() of its scores on the training data
     "meta": {...}}            # data, command, validation loss, licence, ...

Calibration keys of ``meta`` (written by ``scripts/recalibrate_shipped.py``, read by
:mod:`xen_core.eval.recalibrate`): ``calibration_data`` (the normal data the calibration is fitted
on: ``[{"frames": .., "fps": .., "tracks": .., "tracks_format": ..}]``, paths relative to the shared
data folder, never ``dad/``), ``calibration_scores`` (the raw scores fitted, ``{clip: {"frames": [..],
<column>: [..]}}``), ``calibration_frames`` and ``calibration_fraction_above`` (per column).

Keys of ``config`` and ``meta`` that older checkpoints wrote under another name (the shipped ones among them)
are read under their current name: :func:`load_checkpoint` maps them once, through
:func:`xen_core.config.current_keys`; the calibration maps its own (:meth:`Calibration.from_dict`).

It is loaded with ``weights_only=True``, so a file cannot run code. A missing,
truncated or foreign file raises :class:`XenError` at start-up, never a silent
default.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Mapping

from xen_core.config import current_keys
from xen_core.scores.calibration import Calibration
from xen_core.errors import XenError

if TYPE_CHECKING:  # torch is imported where a file is read or written: WEIGHTS_DIR stays light
    import torch

FORMAT = "xen-checkpoint"
VERSION = 1
WEIGHTS_DIR = Path(__file__).resolve().parent / "weights"


@dataclass
class Checkpoint:
    """A loaded checkpoint. ``calibration`` may be empty for a model not yet calibrated."""

    expert: str
    config: dict[str, Any]
    state_dict: dict[str, torch.Tensor]
    calibration: Calibration = field(default_factory=Calibration)
    meta: dict[str, Any] = field(default_factory=dict)
    path: Path | None = None

    def build(self, factory, what: str):
        """Rebuild a model from this checkpoint: ``factory(config)``, then load the weights.

        Raises:
            XenError: When the config does not make a model or the weights do not fit it.
        """
        where = self.path or "checkpoint"
        try:
            model = factory(self.config)
            model.load_state_dict(dict(self.state_dict))
        except (TypeError, ValueError, RuntimeError, KeyError) as e:
            raise XenError(f"{where}: weights do not fit the {what} model ({str(e).splitlines()[0][:200]})") from None
        return model.eval()

    def save(self, path: str | Path) -> None:
        import torch

        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        torch.save(
            {
                "format": FORMAT,
                "version": VERSION,
                "expert": self.expert,
                "config": self.config,
                "state_dict": {k: v.detach().cpu() for k, v in self.state_dict.items()},
                "calibration": self.calibration.to_dict(),
                "meta": self.meta,
            },
            path,
        )
        self.path = path


def load_checkpoint(path: str | Path, expert: str | None = None) -> Checkpoint:
    """Load and validate a checkpoint.

    Args:
        path: The ``.pt`` file.
        expert: When given, the checkpoint must be for this expert.

    Raises:
        XenError: If the file is missing, corrupt, not a xen checkpoint, for
            another expert, or lacks its config or calibration.
    """
    path = Path(path)
    if not path.is_file():
        raise XenError(f"{path}: no such checkpoint file")
    import torch

    try:
        d = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as e:  # torch raises many types for a bad file
        raise XenError(f"{path}: corrupt or unreadable checkpoint ({type(e).__name__}: {str(e).splitlines()[0][:200]})") from None
    if not isinstance(d, dict) or d.get("format") != FORMAT:
        raise XenError(f"{path}: not a xen checkpoint (no format tag {FORMAT!r})")
    if d.get("version") != VERSION:
        raise XenError(f"{path}: checkpoint version {d.get('version')} is not supported (expected {VERSION})")
    for key in ("expert", "config", "state_dict", "calibration"):
        if key not in d:
            raise XenError(f"{path}: checkpoint lacks {key!r}")
    if expert is not None and d["expert"] != expert:
        raise XenError(f"{path}: checkpoint is for the {d['expert']!r} expert, not {expert!r}")
    calibration = Calibration.from_dict(d["calibration"], f"{path}: calibration")
    config, meta = d["config"], d.get("meta", {})
    config = current_keys(config, "config") if isinstance(config, Mapping) else config
    meta = current_keys(meta, "meta") if isinstance(meta, Mapping) else meta
    return Checkpoint(d["expert"], config, d["state_dict"], calibration, meta, path)


def default_checkpoint_path(expert: str) -> Path:
    """The shipped default checkpoint of an expert (``xen_core/weights/<expert>.pt``)."""
    return WEIGHTS_DIR / f"{expert}.pt"


def resolve_checkpoint(path: str | Path | None, expert: str) -> Checkpoint:
    """Load ``path``, or the shipped default of ``expert`` when ``path`` is None."""
    if path is None:
        p = default_checkpoint_path(expert)
        if not p.is_file():
            raise XenError(f"no default {expert} checkpoint shipped at {p}; pass --checkpoint or train one with "
                           f"'xen train {expert}'")
        path = p
    return load_checkpoint(path, expert)
