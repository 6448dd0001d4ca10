"""The parameters of the fusion node: their declaration, and how a live set applies to the aligner and the alarm.

``docs/fusion.md`` lists them. The read-only ones that make the outputs are handed to ``configure`` in one
:class:`FusionOutputs`; ``max_wait``, ``period_wait``, ``stale_after`` and ``jump_threshold`` change the running
aligner; the ``alarm_*`` values of one set are validated together and restart the alarm gate once.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from xen_core import MODEL_RATE_HZ
from xen_core.errors import XenError
from xen_core.experts import ALARM_COLUMNS
from xen_core.fusion.alarm import ALARM_MODES, AlarmGate
from xen_core.fusion.kalman import START_MODES, parse_columns
from xen_core.scores.calibration import Calibration

#: What the alarm topic carries while the fusion is blind.
BLIND_POLICIES = ("raise", "hold", "clear")


@dataclass(frozen=True)
class FusionOutputs:
    """What ``configure`` makes the calibration override and the output topics from (read-only parameters)."""

    calibration_file: str
    calibration: Calibration | None
    alarm_latched: bool
    score_topic: str
    alarm_topic: str
    state_topic: str
    deadline: float
    lease: float


class FusionParameters:
    """The parameter part of :class:`xen_ros.nodes.fusion_node.FusionNode` (a mixin of it)."""

    def _declare_parameters(self, calibration: Calibration | None) -> FusionOutputs:
        """Declare every fusion parameter; the live ones become attributes, the output ones are returned."""
        P = self.declare_param
        if "experts" in getattr(self, "_parameter_overrides", {}):  # a params file that predates the name
            raise XenError("the fusion's parameter 'experts' is called 'columns' (the score columns to fuse)")
        self.columns = parse_columns(P("columns", ",".join(ALARM_COLUMNS), "score columns to fuse: a list like "
                                       "int,beh or ffp,str,int or a variant S, SI, SIB (default: the shipped "
                                       "alarm's)", read_only=True))
        self.start = P("start", "immediate", f"Kalman start mode: {', '.join(START_MODES)}", read_only=True,
                       choices=START_MODES)
        from xen_core.fusion.operating_point import OPTION_HELP, from_option

        # read once at start: a missing or corrupt file is one clear error here, not at the first frame
        self.operating_point = from_option(P("operating_point", "shipped", OPTION_HELP, read_only=True))
        cal_file = P("calibration_file", "", "calibration JSON (xen calibrate / xen calibration show) that "
                                             "overrides the calibrations the experts publish; empty: use theirs",
                     read_only=True)
        self.model_rate_hz = P("model_rate_hz", MODEL_RATE_HZ, "Hz of the experts' frame grid: scores in the "
                               "same 1/rate cell are one frame; 0 matches exact stamps only; also the "
                               "watchdog rate", read_only=True, min_value=0.0, max_value=1000.0)
        max_wait = P("max_wait", 0.5, "seconds (node clock) a frame waits for every live expert after its first "
                                      "score arrived", min_value=0.0, max_value=600.0, on_set=self._set_max_wait)
        P("period_wait", 0.0, "a frame waits for an expert at most this many of its periods "
                                            "(model-rate frames per score, from its score messages) after the "
                                            "frame's first score, capped by max_wait: bounded latency with a slow "
                                            "expert; 0: max_wait only", min_value=0.0, max_value=1000.0,
                        on_set=self._set_period_wait)
        self.stale_after = P("stale_after", 1.0, "an expert that sent nothing for this long (s, node clock, or "
                                                 "stamp lag) is stale and not waited for; no fused frame for this "
                                                 "long = blind", min_value=0.01, max_value=3600.0,
                             on_set=self._set_stale_after)
        self.alarm_cfg = {
            "mode": P("alarm_mode", "threshold", f"alarm rule: {', '.join(ALARM_MODES)}; threshold = the paper's "
                                                 "score > tau", choices=ALARM_MODES,
                      on_set=lambda v: self._set_alarm("mode", v)),
            "on_margin": P("alarm_on_margin", 0.0, "hysteresis: on above tau + margin", min_value=-1e6,
                           max_value=1e6, on_set=lambda v: self._set_alarm("on_margin", v)),
            "off_margin": P("alarm_off_margin", 0.0, "hysteresis: off below tau - margin", min_value=-1e6,
                            max_value=1e6, on_set=lambda v: self._set_alarm("off_margin", v)),
            "k": P("alarm_k", 3, "k-of-n: frames above tau needed", min_value=1, max_value=10000,
                   on_set=lambda v: self._set_alarm("k", v)),
            "n": P("alarm_n", 5, "k-of-n: window in frames", min_value=1, max_value=10000,
                   on_set=lambda v: self._set_alarm("n", v)),
        }
        self.alarm_when_blind = P("alarm_when_blind", "raise", "alarm while blind (no fused frame for "
                                  "stale_after): raise (fail-safe: a planner that gates on the alarm falls back), "
                                  "hold (keep the last fused alarm), clear (false; the planner must watch health)",
                                  choices=BLIND_POLICIES, on_set=lambda v: setattr(self, "alarm_when_blind", v))
        latched = P("alarm_transient_local", True, "alarm publisher is transient-local (late joiners get the "
                                                   "latest alarm)", read_only=True)
        deadline = P("output_deadline", 0.3, "deadline (s) the score, alarm and state publishers offer (DDS "
                                            "deadline QoS: at most this long between two messages; a few model "
                                            "periods): a subscriber that requests a deadline >= this one gets a "
                                            "deadline-missed event when the fusion stalls or dies; 0: none",
                     read_only=True, min_value=0.0, max_value=3600.0)
        lease = P("liveliness_lease", 1.0, "lease (s) of the AUTOMATIC liveliness the score, alarm and state "
                                           "publishers offer: a subscriber that requests a lease >= this one gets "
                                           "a liveliness-changed event this long after the fusion process is gone; "
                                           "0: the middleware's default (infinite)",
                  read_only=True, min_value=0.0, max_value=3600.0)
        score_topic = P("score_topic", "anomaly_score", "final anomaly score (std_msgs/Float32)", read_only=True)
        alarm_topic = P("alarm_topic", "anomaly_alarm", "alarm flag (std_msgs/Bool)", read_only=True)
        state_topic = P("state_topic", "xen/fusion/state", "stamped fusion state (DiagnosticArray)", read_only=True)
        return FusionOutputs(cal_file, calibration, latched, score_topic, alarm_topic, state_topic, deadline, lease)

    def _set_max_wait(self, v: float) -> None:
        if hasattr(self, "aligner"):
            self.aligner.max_wait = v

    def _set_period_wait(self, v: float) -> None:
        if hasattr(self, "aligner"):
            self.aligner.period_wait = v

    def _set_stale_after(self, v: float) -> None:
        self.stale_after = v
        if hasattr(self, "aligner"):
            self.aligner.stale_after = v

    def set_jump_threshold(self, value: float) -> None:
        super().set_jump_threshold(value)
        if hasattr(self, "aligner"):
            self.aligner.jump_threshold = float(value)

    #: parameter name -> key of the alarm gate's configuration
    ALARM_PARAMS = {"alarm_mode": "mode", "alarm_on_margin": "on_margin", "alarm_off_margin": "off_margin",
                    "alarm_k": "k", "alarm_n": "n"}

    def validate_parameters(self, batch: dict[str, Any]) -> str:
        """The alarm gate's configuration after the whole batch must be valid (k <= n in every mode)."""
        cfg = {**self.alarm_cfg, **{self.ALARM_PARAMS[k]: v for k, v in batch.items() if k in self.ALARM_PARAMS}}
        try:
            AlarmGate(**cfg)
        except XenError as e:
            return str(e)
        return ""

    def _set_alarm(self, key: str, value: Any) -> None:
        """Stage one alarm value (validated with its batch); the gate restarts once per batch."""
        self.alarm_cfg = {**self.alarm_cfg, key: value}
        self._alarm_dirty.append(f"{key} = {value}")

    def parameters_applied(self, names: list[str]) -> None:
        if self._alarm_dirty:
            self.gate = AlarmGate(**self.alarm_cfg)
            self.get_logger().info(f"alarm {', '.join(self._alarm_dirty)}: alarm gate restarted")
            self._alarm_dirty = []
