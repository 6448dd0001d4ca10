"""In-process tests of the xen nodes with small fake scorers (one executor, no subprocess).

The fakes of ``harness`` are deterministic, so the fused output of the graph (``ros_harness.Graph``) can be
compared with :class:`xen_core.fusion.kalman.XenFusion` stepped offline over the same frames
(``harness.offline_fused``).
"""
from __future__ import annotations

import math

import numpy as np
import pytest

rclpy = pytest.importorskip("rclpy", reason="rclpy (ros-jazzy-rclpy) not importable")

from harness import make_clip, offline_fused  # noqa: E402
from ros_harness import Graph  # noqa: E402

pytestmark = pytest.mark.ros


@pytest.fixture()
def graph():
    g = Graph()
    yield g
    g.close()


def test_online_equals_offline_frame_by_frame(graph):
    from xen_ros.messages.diagnostics import msg_to_fusion_state

    frames, boxes = make_clip(12)
    expect, _ = offline_fused(frames, boxes, 32, 18)
    for k, (rgb, fb) in enumerate(zip(frames, boxes)):
        graph.publish(k, rgb, fb)
        assert graph.spin_until(lambda: len(graph.states) > k, 10.0), f"frame {k} not fused"
    assert len(graph.scores) == len(expect) == 12
    for k, (got, st_msg, exp) in enumerate(zip(graph.scores, graph.states, expect)):
        stamp, st = msg_to_fusion_state(st_msg)
        assert stamp == k * 100_000_000
        assert np.float32(got) == np.float32(exp.score)
        assert st["score"] == pytest.approx(exp.score, rel=1e-12, abs=1e-12)
        assert st["alarm_raw"] == exp.alarm and st["threshold"] == pytest.approx(exp.threshold)
        for e in ("ffp", "str", "int", "beh"):
            assert st[f"x_{e}"] == pytest.approx(exp.states[e], rel=1e-12, abs=1e-12)
        assert set(st["contributed"]) == set(exp.contributed)


def test_fusion_uses_the_calibrations_the_experts_publish():
    """No calibration given to the fusion: it merges the experts' latched calibration messages."""
    from xen_ros.messages.diagnostics import msg_to_fusion_state

    g = Graph(cal=False)
    try:
        assert g.spin_until(lambda: g.fusion.fusion is not None, 10.0), g.fusion.calibrations.missing()
        frames, boxes = make_clip(6)
        expect, cal = offline_fused(frames, boxes, 32, 18)
        assert g.fusion.fusion.threshold == pytest.approx(cal.ensemble_threshold(("ffp", "str", "int", "beh")))
        for k, (rgb, fb) in enumerate(zip(frames, boxes)):
            g.publish(k, rgb, fb)
            assert g.spin_until(lambda: len(g.states) > k, 10.0), f"frame {k} not fused"
        for m, exp in zip(g.states, expect):
            assert msg_to_fusion_state(m)[1]["score"] == pytest.approx(exp.score, rel=1e-12, abs=1e-12)
    finally:
        g.close()


def test_bad_inputs_counted_no_frame_lost(graph):
    from xen_ros.messages.boxes import Boxes, boxes_to_cloud
    from xen_ros.messages.diagnostics import msg_to_fusion_state
    from xen_ros.messages.images import rgb_to_image

    frames, boxes = make_clip(10)
    for k, (rgb, fb) in enumerate(zip(frames, boxes)):
        stamp = k * 100_000_000
        if k == 3:  # a wrong encoding and a NaN box
            bad = rgb_to_image(rgb, stamp)
            bad.encoding = "yuv422"
            graph.publish(k, rgb, fb, image=bad, cloud=boxes_to_cloud(
                Boxes.from_pixels([(1, math.nan, 1, 1, 1), (2, 5, 5, 2, 2)]), stamp))
        elif k == 4:  # a truncated image and 1000 boxes in one frame
            short = rgb_to_image(rgb, stamp)
            short.data = bytes(short.data[:100])
            many = Boxes.from_pixels([(i, 16, 9, 1, 1) for i in range(1000)])
            graph.publish(k, rgb, fb, image=short, cloud=boxes_to_cloud(many, stamp))
        else:
            if k == 6:  # out-of-order stamps: an image and a box cloud older than the last frame
                graph.publish(0, frames[0], boxes[0], stamp_ns=450_000_000)
            graph.publish(k, rgb, fb)
        assert graph.spin_until(lambda: len(graph.states) > k, 10.0), f"frame {k} not fused"
    stamps = [msg_to_fusion_state(m)[0] for m in graph.states]
    assert stamps == [k * 100_000_000 for k in range(10)]  # every frame fused, the bad ones too
    st = [msg_to_fusion_state(m)[1] for m in graph.states]
    assert "ffp" not in st[3]["contributed"] and "ffp" not in st[4]["contributed"]
    assert "int" in st[3]["contributed"] and "ffp" in st[5]["contributed"]
    c = graph.scene.bad_counts
    assert c["encoding"] == 1 and c["size"] == 1 and c["out_of_order"] == 1
    assert graph.inter.bad_counts["too_many_boxes"] == 1 and graph.inter.bad_counts["out_of_order"] == 1
    assert graph.inter.scorer.bad_boxes == 1  # the NaN box, dropped by the expert's sanitiser
    # /diagnostics carries the counts
    assert graph.spin_until(lambda: any(
        kv.key == "bad_encoding" and kv.value == "1" for m in graph.diags for s in m.status
        if s.name == "xen: scene_expert" for kv in s.values), 5.0)


def test_time_jump_resets_everything(graph):
    from xen_ros.messages.diagnostics import msg_to_fusion_state

    n = 14  # 1.3 s: the jump back at the loop is more than jump_threshold (1 s)
    frames, boxes = make_clip(n)
    expect, _ = offline_fused(frames, boxes, 32, 18)
    for loop in range(2):
        for k, (rgb, fb) in enumerate(zip(frames, boxes)):
            graph.publish(k, rgb, fb, stamp_ns=5_000_000_000 + k * 100_000_000)
            assert graph.spin_until(lambda: len(graph.states) > loop * n + k, 10.0)
    got = [msg_to_fusion_state(m)[1] for m in graph.states]
    assert [g["score"] for g in got[n:]] == pytest.approx([g["score"] for g in got[:n]], rel=1e-12)
    assert [g["score"] for g in got[:n]] == pytest.approx([e.score for e in expect], rel=1e-12)
    assert got[n]["reset"] and not got[n + 1]["reset"]
    assert graph.fusion.resets == 1 and graph.scene.resets == 1 and graph.inter.resets == 1


def test_stale_expert_is_named_and_recovers():
    from xen_ros.messages.diagnostics import msg_to_fusion_state

    g = Graph({"max_wait": 0.3, "stale_after": 0.5})
    try:
        frames, boxes = make_clip(30)
        g.ex.remove_node(g.inter)  # the interaction expert stops answering
        for k in range(15):
            g.publish(k, frames[k], boxes[k])
            assert g.spin_until(lambda: len(g.states) > k, 5.0), f"frame {k} not fused"
            g.spin_until(lambda: False, 0.1)
        st = [msg_to_fusion_state(m)[1] for m in g.states]
        assert all("int" not in s["contributed"] for s in st)
        assert g.fusion.aligner.status["interaction"].stale
        assert "interaction" in g.fusion.diagnostics_values()[1]
        g.ex.add_node(g.inter)
        for k in range(15, 30):
            g.publish(k, frames[k], boxes[k])
            assert g.spin_until(lambda: len(g.states) > k, 5.0)
        st = [msg_to_fusion_state(m)[1] for m in g.states]
        assert not g.fusion.aligner.status["interaction"].stale
        assert "int" in st[-1]["contributed"]
    finally:
        g.close()


def test_scores_in_one_grid_cell_are_one_frame(graph):
    """The scene expert lost the on-grid image and scored the next one (33 ms later): still one frame."""
    from xen_ros.messages.boxes import Boxes, boxes_to_cloud
    from xen_ros.messages.diagnostics import msg_to_fusion_state
    from xen_ros.messages.images import rgb_to_image

    frames, boxes = make_clip(6)
    for k, (rgb, fb) in enumerate(zip(frames, boxes)):
        t = k * 100_000_000
        graph.img_pub.publish(rgb_to_image(rgb, t + 33_000_000))
        graph.box_pub.publish(boxes_to_cloud(Boxes.from_pixels([(i, *b) for i, b in fb.items()]), t))
        assert graph.spin_until(lambda: len(graph.states) > k, 10.0), f"frame {k} not fused"
    graph.spin_until(lambda: False, 0.5)
    assert len(graph.states) == 6  # not 12 half-frames
    for k, m in enumerate(graph.states):
        stamp, st = msg_to_fusion_state(m)
        assert round(stamp * 1e-8) == k
    _, last = msg_to_fusion_state(graph.states[-1])
    assert set(last["contributed"]) == {"ffp", "str", "int", "beh"}
