"""In-process tests of the xen nodes with small fake scorers (one executor, no subprocess).

The fakes have the expert API (``from_checkpoint``/``reset``/``update``,
``calibration``, ``bad_boxes``) and are deterministic, so the fused output of
the graph can be compared with :class:`xen_core.fusion.kalman.XenFusion` stepped
offline over the same frames. ``test_ros_e2e.py`` also uses them (by dotted
path ``test_ros_nodes:FakeScene`` ...) when the real experts cannot run.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

rclpy = pytest.importorskip("rclpy", reason="rclpy (ros-jazzy-rclpy) not importable")

from ros_harness import InProcess, reliable  # noqa: E402
from xen_core.scores.calibration import Calibration, ExpertCalibration  # noqa: E402
from xen_core.errors import XenError  # noqa: E402
from xen_core.fusion.kalman import XenFusion  # noqa: E402
from xen_core.inputs.frame import Frame  # noqa: E402
from xen_core.inputs.tracks import sanitize_boxes  # noqa: E402

pytestmark = pytest.mark.ros


def fake_calibration(names) -> Calibration:
    table = {"ffp": (-0.5, 0.2, -0.2, "real"), "str": (0.3, 0.1, 0.5, "positive"),
             "int": (0.5, 0.2, 0.8, "positive"), "beh": (0.2, 0.1, 0.35, "positive")}
    return Calibration({n: ExpertCalibration(*table[n]) for n in names})


class FakeScene:
    """ffp/str from image statistics; not ready on the first frame after reset."""

    calibration = fake_calibration(("ffp", "str"))

    @classmethod
    def from_checkpoint(cls, path=None):
        return cls()

    def __init__(self):
        self.reset()

    def reset(self):
        self.n = 0

    def update(self, frame, score=True):
        rgb = frame.image
        if not (isinstance(rgb, np.ndarray) and rgb.dtype == np.uint8 and rgb.ndim == 3 and rgb.shape[2] == 3):
            raise XenError("expected RGB uint8")
        self.n += 1
        if self.n < 2 or not score:  # score=False: the multi-rate hook (state advanced, no score)
            return {"ffp": None, "str": None}
        return {"ffp": float(rgb.mean()) / 255.0 - 1.0, "str": float(rgb[..., 0].std()) / 100.0}


class _BoxFake:
    def __init__(self):
        self.bad_boxes = 0
        self.reset()

    def reset(self):
        self.n = 0
        self.prev: dict = {}

    def _clean(self, boxes):
        clean, counts = sanitize_boxes(boxes)
        self.bad_boxes += sum(counts.values())
        return clean


class FakeInteraction(_BoxFake):
    """int = mean |displacement| of tracks over the last frame (+0.1 per box); None for 2 frames."""

    calibration = fake_calibration(("int",))

    @classmethod
    def from_checkpoint(cls, path=None):
        return cls()

    frame_inputs = ("boxes",)

    def update(self, frame):
        return {"int": self._int(frame.boxes)}

    def _int(self, boxes):
        b = self._clean(boxes)
        self.n += 1
        d = [float(np.abs(b[t][:2] - self.prev[t][:2]).sum()) for t in b if t in self.prev]
        self.prev = b
        if self.n < 3:
            return None
        return (float(np.mean(d)) if d else 0.0) + 0.1 * len(b)


class FakeBehavior(_BoxFake):
    """Box-only: beh = mean box area * 10 + frame parity; None on the first frame."""

    calibration = fake_calibration(("beh",))
    frame_inputs = ("boxes",)

    @classmethod
    def from_checkpoint(cls, path=None):
        return cls()

    def update(self, frame):
        return {"beh": self._beh(frame.boxes)}

    def _beh(self, boxes):
        b = self._clean(boxes)
        self.n += 1
        if self.n < 2:
            return None
        return float(np.mean([v[2] * v[3] for v in b.values()]) * 10 if b else 0.0) + 0.01 * (self.n % 2)


FAKES = {"scene": FakeScene, "interaction": FakeInteraction, "behavior": FakeBehavior}


def make_clip(n: int, w: int = 32, h: int = 18, seed: int = 0):
    """n frames and per-frame boxes {tid: [cx, cy, bw, bh]} in pixels (moving tracks)."""
    rng = np.random.default_rng(seed)
    frames = [rng.integers(0, 256, (h, w, 3), dtype=np.uint8) for _ in range(n)]
    boxes = []
    for k in range(n):
        fb = {1: [4.0 + k, 5.0, 4.0, 3.0], 2: [20.0, 8.0 + 0.5 * k, 6.0, 4.0]}
        if k % 4 == 3:
            fb[9] = [10.0, 10.0, 2.0, 2.0]
        boxes.append(fb)
    return frames, boxes


def offline_fused(frames, boxes, w, h, experts=("ffp", "str", "int", "beh"), interaction=None):
    """What `xen score` + `xen fuse` compute with the fakes (``interaction``: another interaction fake):
    every frame scored, then XenFusion."""
    sc, it, bh = FakeScene(), interaction or FakeInteraction(), FakeBehavior()
    cal = sc.calibration.merged(it.calibration).merged(bh.calibration)
    fusion = XenFusion(cal, experts)
    out = []
    for rgb, fb in zip(frames, boxes):
        nb = {t: [b[0] / w, b[1] / h, b[2] / w, b[3] / h] for t, b in fb.items()}
        raw = {**sc.update(Frame(0.0, rgb)), "int": it._int(nb), "beh": bh._beh(nb)}
        out.append(fusion.update(raw))
    return out, cal


class Graph(InProcess):
    """The four nodes plus a test node in one executor."""

    def __init__(self, overrides=None, cal=None, interaction=None):
        from rclpy.parameter import Parameter

        from xen_ros.nodes.expert_node import GenericExpertNode
        from xen_ros.nodes.fusion_node import FusionNode

        super().__init__("xen_test_io")
        # every expert fused (the shipped alarm leaves the scene out): the graph's mechanics on all four columns
        ov = {"image_width": 32, "image_height": 18, "qos_depth": 50, "max_wait": 2.0, "stale_after": 100.0,
              "experts": "ffp,str,int,beh", **(overrides or {})}

        def params(*names):
            return [Parameter(k, value=v) for k, v in ov.items() if k in names]

        common = ("qos_depth", "jump_threshold", "diagnostics_period")
        box = common + ("image_width", "image_height", "max_boxes", "boxes_type")
        self.scene = GenericExpertNode("scene", scorer=FakeScene(), context=self.ctx,
                                       parameter_overrides=params(*common))
        self.inter = GenericExpertNode("interaction", scorer=interaction or FakeInteraction(), context=self.ctx,
                                       parameter_overrides=params(*box))
        self.beh = GenericExpertNode("behavior", scorer=FakeBehavior(), context=self.ctx,
                                     parameter_overrides=params(*box))
        if cal is None:
            cal = FakeScene.calibration.merged(FakeInteraction.calibration).merged(FakeBehavior.calibration)
        # cal=False: the fusion gets the calibrations the expert nodes publish (xen/<expert>/calibration)
        self.fusion = FusionNode(calibration=cal or None, context=self.ctx, parameter_overrides=params(
            *common, "max_wait", "stale_after", "alarm_mode", "experts"))
        from diagnostic_msgs.msg import DiagnosticArray
        from sensor_msgs.msg import Image, PointCloud2
        from std_msgs.msg import Float32

        q = reliable(50)
        self.img_pub = self.publisher(Image, "camera/image_raw", q)
        self.box_pub = self.publisher(PointCloud2, "tracks", q)
        self.scores = self.collect(Float32, "anomaly_score", q, lambda m: m.data)
        self.states = self.collect(DiagnosticArray, "xen/fusion/state", q)
        self.diags = self.collect(DiagnosticArray, "diagnostics", q)
        self.add(self.scene, self.inter, self.beh, self.fusion, self.io)
        self.spin_until(lambda: self.img_pub.get_subscription_count() and self.box_pub.get_subscription_count() >= 2,
                        5.0)

    def publish(self, k, rgb, boxes_px, stamp_ns=None, image=None, cloud=None):
        from xen_ros.messages.boxes import Boxes, boxes_to_cloud
        from xen_ros.messages.images import rgb_to_image

        stamp = k * 100_000_000 if stamp_ns is None else stamp_ns
        self.img_pub.publish(image if image is not None else rgb_to_image(rgb, stamp))
        self.box_pub.publish(cloud if cloud is not None else boxes_to_cloud(
            Boxes.from_pixels([(t, *b) for t, b in boxes_px.items()]), stamp))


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
