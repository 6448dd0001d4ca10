"""``diagnostic_msgs/DiagnosticArray`` messages: per-expert scores, the fusion state and ``/diagnostics``
statuses (see :mod:`xen_ros.messages` for the key/values)."""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping, Sequence

from xen_core.experts import LOWPASS_COLUMNS
from xen_core.errors import XenError
from xen_ros.messages.common import ConversionError, header, stamp_to_ns

#: Score status names.
SCORE_PREFIX = "xen/"
FUSION_STATUS = "xen/fusion"
#: Message of a score status whose expert looked at the frame and found nothing to score.
NOTHING_TO_SCORE = "nothing to score"


def fmt_float(v: float | None) -> str:
    """A float as text that round-trips exactly (``nan`` for None)."""
    return "nan" if v is None or not math.isfinite(float(v)) else repr(float(v))


def parse_float(text: str) -> float | None:
    """Inverse of :func:`fmt_float`: None for ``nan``/empty/unparseable."""
    try:
        v = float(text)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


@dataclass
class ScoreValue:
    """One expert score as published: ``raw`` (None = no score), its normalised value and WARN flag;
    ``nothing_to_score``: no score because the expert found nothing to score in the frame (not a fault)."""

    raw: float | None
    normalized: float | None = None
    warn: bool = False
    smoothed: float | None = None
    message: str = ""
    nothing_to_score: bool = False


def scores_to_diagnostic(stamp_ns: int, frame_id: str, scores: Mapping[str, ScoreValue], hardware_id: str = "",
                         extra: Mapping[str, str] | None = None):
    """Per-expert scores -> ``DiagnosticArray`` (one status ``xen/<expert>`` per score)."""
    from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue

    arr = DiagnosticArray(header=header(stamp_ns, frame_id))
    for name, s in scores.items():
        valid = s.raw is not None and math.isfinite(s.raw)
        kv = [KeyValue(key="raw", value=fmt_float(s.raw)), KeyValue(key="normalized", value=fmt_float(s.normalized)),
              KeyValue(key="valid", value="true" if valid else "false")]
        if s.smoothed is not None or name in LOWPASS_COLUMNS:
            kv.append(KeyValue(key="smoothed", value=fmt_float(s.smoothed)))
        nothing = not valid and s.nothing_to_score
        if not valid:
            kv.append(KeyValue(key="nothing_to_score", value="true" if nothing else "false"))
        for k, v in (extra or {}).items():
            kv.append(KeyValue(key=k, value=str(v)))
        arr.status.append(DiagnosticStatus(
            level=DiagnosticStatus.WARN if (valid and s.warn) else DiagnosticStatus.OK,
            name=SCORE_PREFIX + name, message=s.message or ("above threshold" if valid and s.warn else
                                                              "" if valid else
                                                              NOTHING_TO_SCORE if nothing else "no score"),
            hardware_id=hardware_id, values=kv))
    return arr


def diagnostic_to_scores(msg: Any) -> tuple[int, dict[str, float | None]]:
    """``DiagnosticArray`` of expert scores -> ``(stamp_ns, {expert: raw or None})``.

    Statuses not named ``xen/<expert>`` are ignored.

    Raises:
        ConversionError: ``scores`` when no status is a xen score.
    """
    from xen_core.experts import fused_experts

    columns = {c for s in fused_experts() for c in s.columns}
    out: dict[str, float | None] = {}
    for st in msg.status:
        name = str(st.name)
        if not name.startswith(SCORE_PREFIX) or name[len(SCORE_PREFIX):] not in columns:
            continue
        vals = {kv.key: kv.value for kv in st.values}
        raw = parse_float(vals.get("raw", "nan")) if vals.get("valid", "true") == "true" else None
        out[name[len(SCORE_PREFIX):]] = raw
    if not out:
        raise ConversionError("scores", "score message has no xen/<expert> status")
    return stamp_to_ns(msg.header.stamp), out


def nothing_to_score(msg: Any) -> tuple[str, ...]:
    """The columns of an expert's score message without a score because it found nothing to score (their
    status says ``nothing_to_score = true``), in message order."""
    out = []
    for st in msg.status:
        name = str(st.name)
        if name.startswith(SCORE_PREFIX) and any(kv.key == "nothing_to_score" and kv.value == "true"
                                                 for kv in st.values):
            out.append(name[len(SCORE_PREFIX):])
    return tuple(out)


def score_period(msg: Any) -> int | None:
    """The ``period`` (model-rate frames per score) an expert's score message declares, None without one."""
    for st in msg.status:
        if str(st.name).startswith(SCORE_PREFIX):
            for kv in st.values:
                if kv.key == "period":
                    try:
                        k = int(kv.value)
                    except ValueError:
                        raise ConversionError("scores", f"score message period {kv.value!r} is not an integer") \
                            from None
                    if k < 1:
                        raise ConversionError("scores", f"score message period {k} is below 1")
                    return k
            return None
    return None


#: Health values of the fusion state.
HEALTH = ("ok", "degraded", "blind")


def fusion_state_to_msg(stamp_ns: int, frame_id: str, step: Any, alarm: bool, missing: Sequence[str] = (),
                        reset: bool = False, hardware_id: str = "fusion", health: str = "ok",
                        stale: Sequence[str] = (), columns: Sequence[str] = (), threshold: float | None = None,
                        fresh: Sequence[str] | None = None, fresh_for: Mapping[str, float] | None = None,
                        nothing_to_score: Sequence[str] = ()):
    """A :class:`xen_core.fusion.kalman.FusionStep` -> the fusion-state ``DiagnosticArray`` (layout in the module doc).

    ``step = None`` is a watchdog heartbeat (``fused = false``): ``columns`` names the ``x_``/``norm_``
    keys (all ``nan``) and ``threshold`` the ensemble threshold. ``fresh``: the columns with a fresh score
    (key ``fresh``; default: those that contributed); ``fresh_for``: ``{column: seconds a score stays fresh}``
    (keys ``fresh_for_<column>``, the declared period of its expert); ``nothing_to_score``: the columns
    without a fresh score because their expert found nothing to score (key ``nothing_to_score``; they leave
    ``health`` at ``ok``).
    """
    from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue

    if health not in HEALTH:
        raise XenError(f"health must be one of {','.join(HEALTH)}, got {health!r}")
    if step is None:
        nan = float("nan")
        kv = [("score", "nan"), ("threshold", fmt_float(threshold)), ("alarm", "true" if alarm else "false"),
              ("alarm_raw", "false")]
        kv += [(f"x_{e}", "nan") for e in columns] + [("x_s", "nan")] + [(f"norm_{e}", fmt_float(nan))
                                                                         for e in columns]
        kv += [("contributed", ""), ("missing", ",".join(missing)), ("reset", "false")]
    else:
        kv = [("score", fmt_float(step.score)), ("threshold", fmt_float(step.threshold)),
              ("alarm", "true" if alarm else "false"), ("alarm_raw", "true" if step.alarm else "false")]
        kv += [(f"x_{e}", fmt_float(v)) for e, v in step.states.items()]
        kv += [("x_s", fmt_float(step.score))]
        kv += [(f"norm_{e}", fmt_float(v)) for e, v in step.normalized.items()]
        kv += [("contributed", ",".join(step.contributed)), ("missing", ",".join(missing)),
               ("reset", "true" if reset else "false")]
    if fresh is None:
        fresh = () if step is None else step.contributed
    kv += [("health", health), ("fused", "false" if step is None else "true"), ("stale", ",".join(stale)),
           ("fresh", ",".join(fresh)), ("nothing_to_score", ",".join(nothing_to_score))]
    kv += [(f"fresh_for_{e}", fmt_float(v)) for e, v in (fresh_for or {}).items()]
    level = (DiagnosticStatus.ERROR if health == "blind" else DiagnosticStatus.WARN if alarm
             else DiagnosticStatus.OK)
    message = "; ".join(m for m in ("alarm" if alarm else "", "" if health == "ok" else health) if m)
    st = DiagnosticStatus(level=level, name=FUSION_STATUS, message=message, hardware_id=hardware_id,
                          values=[KeyValue(key=k, value=v) for k, v in kv])
    return DiagnosticArray(header=header(stamp_ns, frame_id), status=[st])


def msg_to_fusion_state(msg: Any) -> tuple[int, dict[str, Any]]:
    """The fusion-state ``DiagnosticArray`` -> ``(stamp_ns, {key: float | bool | str})``.

    Raises:
        ConversionError: ``state`` when there is no ``xen/fusion`` status.
    """
    for st in msg.status:
        if st.name == FUSION_STATUS:
            out: dict[str, Any] = {}
            for kv in st.values:
                if kv.value in ("true", "false"):
                    out[kv.key] = kv.value == "true"
                elif kv.key in ("contributed", "missing", "stale", "fresh", "nothing_to_score"):
                    out[kv.key] = tuple(x for x in kv.value.split(",") if x)
                elif kv.key == "health":
                    out[kv.key] = kv.value
                else:
                    v = parse_float(kv.value)
                    out[kv.key] = math.nan if v is None else v
            return stamp_to_ns(msg.header.stamp), out
    raise ConversionError("state", "no xen/fusion status in the message")


def diagnostic_status(name: str, level: str, message: str, values: Mapping[str, Any], hardware_id: str = ""):
    """A ``DiagnosticStatus`` with ``level`` ``ok``/``warn``/``error``/``stale`` and stringified values."""
    from diagnostic_msgs.msg import DiagnosticStatus, KeyValue

    lv = {"ok": DiagnosticStatus.OK, "warn": DiagnosticStatus.WARN, "error": DiagnosticStatus.ERROR,
          "stale": DiagnosticStatus.STALE}[level]
    return DiagnosticStatus(level=lv, name=name, message=message, hardware_id=hardware_id,
                            values=[KeyValue(key=str(k), value=v if isinstance(v, str) else
                                             (f"{v:.6g}" if isinstance(v, float) else str(v)))
                                    for k, v in values.items()])
