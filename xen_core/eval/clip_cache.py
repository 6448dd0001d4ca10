"""The per-clip scores cache of a scoring run: one resumable file per clip, keyed on what its scores depend on.

A :class:`ClipStore` keeps each clip's raw scores in ``folder/<clip>.csv`` (``OUTPUT/clips/`` of ``xen
evaluate``; written atomically by :func:`write_clip_csv`). The first line records the stamp
(:func:`checkpoint_stamp`: the model rate and the SHA-256 of every scorer's checkpoint); a file is read back
(:meth:`ClipStore.load`) only when it has the store's stamp, so a changed checkpoint scores the clip again; a
stamp that an older file wrote under other key names is read under the current ones (``current_keys``).
Floats are written with ``repr``, which round-trips exactly: a clip read back has the scores it was written with.
"""
from __future__ import annotations

import csv
import io
import json
import math
import os
import urllib.parse
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np

from xen_core import MODEL_RATE_HZ
from xen_core.config import current_keys
from xen_core.errors import XenError
from xen_core.scores.io import ClipScores

#: First-line marker of a per-clip scores file.
HEADER = "# xen clip scores "


def checkpoint_stamp(names: Sequence[str], checkpoints: str | Path | None = None,
                     model_rate_hz: float = MODEL_RATE_HZ) -> dict[str, Any]:
    """What a clip's raw scores depend on besides the clip: the model rate and, per scorer, the SHA-256 of
    the checkpoint it loads (``<checkpoints>/<file>`` when that exists, else the shipped default, as
    :func:`xen_core.experts.offline.load_scorers` picks it)."""
    from xen_core.checkpoint import WEIGHTS_DIR
    from xen_core.experts import get
    from xen_core.inputs.detect import file_sha256

    sums = {}
    for n in names:
        spec = get(n)
        cand = Path(checkpoints) / spec.checkpoint if checkpoints is not None else None
        path = cand if cand is not None and cand.is_file() else WEIGHTS_DIR / spec.checkpoint
        sums[n] = file_sha256(path) if path.is_file() else "missing"
    return {"model_rate_hz": float(model_rate_hz), "checkpoints": sums}


def _normal(stamp: Mapping[str, Any]) -> Any:
    return json.loads(json.dumps(stamp, sort_keys=True))


def write_clip_csv(path: str | Path, clip: str, scores: ClipScores, stamp: Mapping[str, Any]) -> None:
    """One clip's raw scores: a ``# xen clip scores {json}`` line, then the scores CSV (``clip,frame,...``).

    Floats are written with ``repr`` (shortest exact round trip), NaN as an empty cell. Written to a
    temporary file and renamed, so a killed run leaves either the whole file or none.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    buf = io.StringIO()
    buf.write(HEADER + json.dumps({"clip": clip, "stamp": _normal(stamp)}, sort_keys=True) + "\n")
    cols = list(scores.columns)
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["clip", "frame", *cols])
    for i, fr in enumerate(scores.frames):
        cells = []
        for c in cols:
            v = float(scores.columns[c][i])
            cells.append("" if math.isnan(v) else repr(v))
        w.writerow([clip, int(fr), *cells])
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(buf.getvalue())
    os.replace(tmp, path)


def read_clip_csv(path: str | Path) -> tuple[str, dict[str, Any], ClipScores]:
    """``(clip, stamp, scores)`` of a file written by :func:`write_clip_csv` (the stamp under its current keys).

    Raises:
        XenError: When the file is not such a file (no header line, bad cells).
    """
    path = Path(path)
    text = path.read_text()
    first, _, body = text.partition("\n")
    if not first.startswith(HEADER):
        raise XenError(f"{path}: not a xen clip scores file (no '{HEADER.strip()}' line)")
    try:
        head = json.loads(first[len(HEADER):])
        rows = list(csv.reader(io.StringIO(body)))
        cols = rows[0][2:]
        frames = np.array([int(r[1]) for r in rows[1:]], dtype=np.int64)
        values = {c: np.array([float(r[2 + j]) if r[2 + j] != "" else np.nan for r in rows[1:]], dtype=float)
                  for j, c in enumerate(cols)}
        return str(head["clip"]), current_keys(head["stamp"], "clip_stamp"), ClipScores(frames, values)
    except (ValueError, KeyError, IndexError, TypeError, AttributeError) as e:  # AttributeError: a stamp not a dict
        raise XenError(f"{path}: unreadable clip scores file ({e})") from None


class ClipStore:
    """``folder/<clip>.csv`` per clip (the clip name URL-quoted), each with the run's ``stamp``."""

    def __init__(self, folder: str | Path, stamp: Mapping[str, Any]) -> None:
        self.folder = Path(folder)
        self.stamp = _normal(stamp)

    def path(self, clip: str) -> Path:
        return self.folder / (urllib.parse.quote(clip, safe="") + ".csv")

    def load(self, clip: str) -> ClipScores | None:
        """The stored scores of ``clip`` when its file exists, reads and has this store's stamp; else None."""
        p = self.path(clip)
        if not p.is_file():
            return None
        try:
            name, stamp, scores = read_clip_csv(p)
        except (XenError, OSError):
            return None
        return scores if name == clip and stamp == self.stamp else None

    def save(self, clip: str, scores: ClipScores) -> None:
        write_clip_csv(self.path(clip), clip, scores, self.stamp)
