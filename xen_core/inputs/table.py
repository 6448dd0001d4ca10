"""The one reader of a CSV table's header: stripped names, checked against the columns a format needs."""
from __future__ import annotations

import csv
from pathlib import Path
from typing import IO, Sequence

from xen_core.errors import XenError


def dict_reader(f: IO[str], path: str | Path, required: Sequence[str], expected: str | None = None) -> csv.DictReader:
    """A :class:`csv.DictReader` over ``f`` whose field names are the stripped header, which has ``required``.

    Args:
        f: The open file (``newline=""``).
        path: Its path, for the messages.
        required: Columns the header must have.
        expected: The columns to name when the file is empty (default: ``required``).

    Raises:
        XenError: An empty file, or a header without one of ``required``.
    """
    reader = csv.DictReader(f)
    header = [h.strip() for h in (reader.fieldnames or [])]
    if not header:
        raise XenError(f"{path}: empty file (expected a header with columns {expected or ','.join(required)})")
    reader.fieldnames = header
    missing = [c for c in required if c not in header]
    if missing:
        raise XenError(f"{path}: missing column(s) {','.join(missing)}; found {','.join(header)}")
    return reader
