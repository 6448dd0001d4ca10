"""The user-facing CSV formats: per-frame expert scores, labels and fused output.

Scores CSV (``xen score`` writes it, ``xen calibrate`` / ``xen fuse`` read it)::

    clip,frame,ffp,str,int,beh

Any subset of the four score columns may be present. An empty cell means "no
score": leading empties in a clip mean the expert is not ready yet, later
empties mean a missing score (a dropped message). Frames are integers,
strictly increasing within a clip, and the rows of a clip are contiguous.

Labels CSV: ``clip,frame,label`` (0 normal, 1 anomalous), with optional
``category`` (DoTA code such as ``ST`` or ``VO-N``) and ``ego`` (0/1) columns.

In memory a clip's scores are float arrays with NaN for "no score". A literal
``nan`` in a file is rejected: it is almost always a bug upstream.
"""
from __future__ import annotations

import csv
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Mapping, Sequence

import numpy as np

from xen_core.errors import XenError
from xen_core.inputs.table import dict_reader


@dataclass
class ClipScores:
    """Per-frame scores of one clip: ``frames`` and one float array per column (NaN = none)."""

    frames: np.ndarray
    columns: dict[str, np.ndarray] = field(default_factory=dict)

    def __len__(self) -> int:
        return len(self.frames)


@dataclass
class ClipLabels:
    """Per-frame labels of one clip, with optional per-clip category and ego flag."""

    frames: np.ndarray
    labels: np.ndarray
    category: str | None = None
    ego: int | None = None


def _open_rows(path: str | Path, required: Sequence[str]) -> tuple[list[str], list[dict[str, str]]]:
    path = Path(path)
    if not path.is_file():
        raise XenError(f"{path}: no such file")
    with path.open(newline="") as f:
        reader = dict_reader(f, path, required)
        header = list(reader.fieldnames or [])
        rows = list(reader)
    if not rows:
        raise XenError(f"{path}: no data rows")
    return header, rows


def _parse_float(text: str, where: str) -> float:
    text = (text or "").strip()
    if text == "":
        return math.nan
    try:
        value = float(text)
    except ValueError:
        raise XenError(f"{where}: not a number: {text!r}") from None
    if not math.isfinite(value):
        raise XenError(f"{where}: {text!r} is not a finite score (leave the cell empty for 'no score')")
    return value


def _parse_int(text: str, where: str) -> int:
    try:
        return int((text or "").strip())
    except ValueError:
        raise XenError(f"{where}: frame must be an integer, got {text!r}") from None


def _group(path: Path, rows: list[dict[str, str]]) -> dict[str, list[tuple[int, dict[str, str]]]]:
    clips: dict[str, list[tuple[int, dict[str, str]]]] = {}
    last_clip = None
    for i, row in enumerate(rows, start=2):
        clip = (row.get("clip") or "").strip()
        if not clip:
            raise XenError(f"{path}:{i}: empty clip name")
        if clip != last_clip and clip in clips:
            raise XenError(f"{path}:{i}: rows of clip {clip!r} are not contiguous")
        frame = _parse_int(row.get("frame", ""), f"{path}:{i}")
        group = clips.setdefault(clip, [])
        if group and frame <= group[-1][0]:
            raise XenError(f"{path}:{i}: frames of clip {clip!r} must increase ({group[-1][0]} then {frame})")
        group.append((frame, row))
        last_clip = clip
    return clips


def read_scores_csv(path: str | Path, columns: Iterable[str] | None = None,
                    any_of: Iterable[str] | None = None) -> dict[str, ClipScores]:
    """Read a scores (or fused) CSV into ``{clip: ClipScores}``.

    Args:
        path: The CSV file.
        columns: Score columns to read (all must be present).
        any_of: Without ``columns``: read whichever of these are present (at least one must be; the caller
            passes the registry's score columns). With neither: every column but ``clip`` and ``frame``.

    Raises:
        XenError: On a missing file or column, a non-numeric or NaN cell, or
            frames out of order.
    """
    path = Path(path)
    header, rows = _open_rows(path, ["clip", "frame"])
    if columns is None:
        known = [c for c in header if c not in ("clip", "frame")] if any_of is None else list(any_of)
        columns = [c for c in known if c in header]
        if not columns:
            raise XenError(f"{path}: no score column; expected any of {','.join(known) or 'a score column'}, "
                           f"found {','.join(header)}")
    else:
        columns = list(columns)
        missing = [c for c in columns if c not in header]
        if missing:
            raise XenError(f"{path}: missing column(s) {','.join(missing)}; found {','.join(header)}")
    out: dict[str, ClipScores] = {}
    for clip, group in _group(path, rows).items():
        frames = np.array([f for f, _ in group], dtype=np.int64)
        cols = {
            c: np.array([_parse_float(r.get(c, ""), f"{path}: clip {clip} frame {f} column {c}") for f, r in group])
            for c in columns
        }
        if all(np.isnan(v).all() for v in cols.values()):
            raise XenError(f"{path}: clip {clip!r} is empty: no score in any of {','.join(columns)}")
        out[clip] = ClipScores(frames, cols)
    return out


def write_scores_csv(
    path: str | Path,
    clips: Mapping[str, ClipScores],
    columns: Sequence[str] | None = None,
    float_format: str = "{:.9g}",
) -> None:
    """Write ``{clip: ClipScores}`` as CSV; NaN cells are written empty."""
    if columns is None:
        names: list[str] = []
        for c in clips.values():
            names += [k for k in c.columns if k not in names]
        columns = names
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["clip", "frame", *columns])
        for clip, c in clips.items():
            for i, frame in enumerate(c.frames):
                cells = []
                for name in columns:
                    v = c.columns[name][i] if name in c.columns else math.nan
                    cells.append("" if v is None or (isinstance(v, float) and math.isnan(v)) else
                                 (float_format.format(v) if isinstance(v, (float, np.floating)) else str(v)))
                w.writerow([clip, int(frame), *cells])


def read_labels_csv(path: str | Path) -> dict[str, ClipLabels]:
    """Read a labels CSV into ``{clip: ClipLabels}`` (labels must be 0 or 1)."""
    path = Path(path)
    header, rows = _open_rows(path, ["clip", "frame", "label"])
    out: dict[str, ClipLabels] = {}
    for clip, group in _group(path, rows).items():
        labels = []
        for f, r in group:
            v = _parse_float(r["label"], f"{path}: clip {clip} frame {f} column label")
            if v not in (0.0, 1.0):
                raise XenError(f"{path}: clip {clip} frame {f}: label must be 0 or 1, got {r['label']!r}")
            labels.append(int(v))
        category = (group[0][1].get("category") or "").strip() or None if "category" in header else None
        ego = None
        if "ego" in header and (group[0][1].get("ego") or "").strip() != "":
            ego = _parse_int(group[0][1]["ego"], f"{path}: clip {clip} column ego")
        out[clip] = ClipLabels(np.array([f for f, _ in group], dtype=np.int64), np.array(labels, dtype=np.int64),
                               category, ego)
    return out


def write_labels_csv(path: str | Path, labels: Mapping[str, ClipLabels]) -> None:
    """Write labels in the labels CSV format (with category/ego when any clip has them)."""
    has_cat = any(l.category for l in labels.values())
    has_ego = any(l.ego is not None for l in labels.values())
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["clip", "frame", "label"] + (["category"] if has_cat else []) + (["ego"] if has_ego else []))
        for clip, l in labels.items():
            for fr, lab in zip(l.frames, l.labels):
                row = [clip, int(fr), int(lab)]
                if has_cat:
                    row.append(l.category or "")
                if has_ego:
                    row.append("" if l.ego is None else int(l.ego))
                w.writerow(row)


def scores_to_meta(scores: Mapping[str, ClipScores]) -> dict[str, dict[str, list]]:
    """``{clip: {"frames": [...], column: [...]}}`` (plain lists, for a checkpoint's ``meta["calibration_scores"]``)."""
    return {k: {"frames": [int(f) for f in c.frames], **{col: [float(v) for v in vals] for col, vals in c.columns.items()}}
            for k, c in scores.items()}


def scores_from_meta(d: Mapping[str, Mapping[str, Sequence]]) -> dict[str, ClipScores]:
    """Inverse of :func:`scores_to_meta`."""
    return {k: ClipScores(np.asarray(v["frames"], np.int64),
                          {col: np.asarray(vals, float) for col, vals in v.items() if col != "frames"})
            for k, v in d.items()}
