"""The data bundled with the package: the demo clip (Udacity ``solidWhiteRight``, MIT, 640x360) and its tracks.

Light on purpose (no numpy): ``xen demo --help`` and the bench read these paths at start-up.
"""
from __future__ import annotations

from pathlib import Path

DEMO_DIR = Path(__file__).resolve().parents[1] / "data" / "demo"
DEMO_CLIP = DEMO_DIR / "solidWhiteRight.mp4"
DEMO_TRACKS = DEMO_DIR / "solidWhiteRight.tracks.csv"
