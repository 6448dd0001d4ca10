"""The overlay drawing (xen_core/overlay.py): the boxes' contributions, their colours, the banner."""
from __future__ import annotations

import numpy as np
import pytest

from xen_core.overlay import box_contributions, contribution_color, render_overlay


def test_box_contributions_by_hand():
    class Beh:
        last_object_scores = {3: 0.5, 7: 2.0}

    class Int:
        last_object_scores = None
        last_pairs = [(1, 2, 0.1, 0.4), (1, 5, 0.2, 0.8)]

    assert box_contributions(Beh(), 0.5) == {3: 1.0, 7: 4.0}
    assert box_contributions(Int(), 0.4) == pytest.approx({1: 1.5, 2: 1.0, 5: 2.0})  # mean loss of its pairs
    assert box_contributions(object(), 1.0) == {}
    assert box_contributions(Beh(), None) == {3: 0.5, 7: 2.0}  # no threshold: the raw scores


def test_colours_and_drawing():
    assert contribution_color(None) == (160, 160, 160)
    assert contribution_color(0.0) == (0, 200, 0) and contribution_color(1.0) == (255, 0, 0)
    assert contribution_color(5.0) == (255, 0, 0) and contribution_color(0.5)[0] == 255
    rgb = np.zeros((180, 320, 3), np.uint8)
    out = render_overlay(rgb, {1: (20, 20, 40, 30), 2: (200, 20, 40, 30), 3: (120, 60, 30, 20)},
                         {1: 0.0, 2: 1.2}, [0.1, 0.5, 2.0], tau=1.0, alarm=True, health="degraded", stamp_s=1.5)
    assert out.shape == rgb.shape and out.dtype == np.uint8 and not np.shares_memory(out, rgb)
    assert tuple(out[35, 20]) == (0, 200, 0)  # left edge of box 1: green
    assert tuple(out[35, 200]) == (255, 0, 0)  # box 2 above its threshold: red
    assert tuple(out[70, 120]) == (160, 160, 160)  # box 3: no contribution, grey
    assert tuple(out[90, 319]) == (255, 40, 40)  # the alarm frame
    quiet = render_overlay(rgb, {}, {}, [], tau=None, alarm=False)
    assert tuple(quiet[90, 319]) == (0, 0, 0)


def test_banner_names_nothing_to_score_and_stays_green():
    """An expert that found nothing to score is named in the banner, which keeps the colour of ``ok``."""
    rgb = np.full((360, 640, 3), 255, np.uint8)  # white: the banner's black box is measurable

    def banner(**kw):
        img = render_overlay(rgb, {}, {}, [0.1], tau=1.0, alarm=False, **kw)
        box = img[:30]
        colours = {tuple(int(v) for v in px) for px in box.reshape(-1, 3)}
        return int((img[1].sum(axis=1) == 0).sum()), colours

    w_ok, c_ok = banner()
    w_named, c_named = banner(nothing_to_score=("int", "beh"))
    w_degraded, c_degraded = banner(health="degraded")
    assert w_named > w_ok and (60, 220, 60) in c_named and (255, 170, 0) not in c_named
    assert (255, 170, 0) in c_degraded and (60, 220, 60) in c_ok
