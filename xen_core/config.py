"""The constants every layer may read (the model rate, the KDE supports), and one (de)serialiser for the model
configs that travel inside checkpoints, with the one reader of keys that older files wrote under another name.

Every model config is a dataclass that inherits :class:`ModelConfig`. ``to_dict`` gives plain JSON types
(tuples become lists, nested configs become dicts); ``from_dict`` turns them back, ignoring keys the
dataclass does not know (older checkpoints carry extra bookkeeping such as ``profile``).
"""
from __future__ import annotations

import dataclasses
import typing
from typing import Any, Mapping, TypeVar

C = TypeVar("C", bound="ModelConfig")

#: The model rate of the experts in Hz (DoTA is 10 fps); also ``xen_core.MODEL_RATE_HZ``.
MODEL_RATE_HZ = 10.0
#: Supports of the KDE of a score (``xen_core.scores.calibration``, Sec. 5.1): the score's range, whose
#: boundary is reflected. Each registry entry names one per column (``ExpertSpec.support``).
SUPPORTS = ("real", "positive", "nonnegative")
#: The false-alarm budget that sets an alarm's τ (alarm onsets per hour of normal driving): the camera benchmark
#: (:mod:`xen_core.eval.crossval`) and the shipped operating point.
BUDGET_PER_HOUR = 10.0
#: The low-pass cut-off of int / beh (Hz) of the paper and of the shipped calibrations: the default of every
#: low-pass (:mod:`xen_core.scores.lowpass`) and calibration (``Calibration.cutoff_hz``).
LOWPASS_CUTOFF_HZ = 0.2
#: Candidate low-pass cut-offs of int / beh (Hz) that the camera benchmark chooses from: the paper's 0.2 Hz to 2 Hz.
CUTOFFS_HZ = (LOWPASS_CUTOFF_HZ, 0.5, 1.0, 2.0)


#: Keys that older checkpoints, calibration files and messages wrote under another name: ``{part: {old: new}}``,
#: where ``part`` names the dict that holds them (``config``, ``meta``, ``calibration``, ``calibration.lowpass``,
#: ...). :func:`current_keys` is the one place that reads them; writers write the new names only.
RENAMED_KEYS: dict[str, dict[str, str]] = {
    # A calibration's score columns (and its low-passed and novelty columns), once written as "experts"; the model
    # rate (a checkpoint's config and meta: scene, the baselines; a calibration; a clip cache stamp), once "rate_hz"
    # or "fs".
    "calibration": {"experts": "columns", "fs": "model_rate_hz"},
    "calibration.lowpass": {"experts": "columns"},
    "calibration.novelty": {"experts": "columns"},
    "config": {"rate_hz": "model_rate_hz"},
    "meta": {"rate_hz": "model_rate_hz"},
    "clip_stamp": {"rate_hz": "model_rate_hz"},
}


def current_keys(d: Mapping[str, Any], part: str) -> dict[str, Any]:
    """``d`` with every old key of ``RENAMED_KEYS[part]`` under its current name.

    A key present under both names keeps the current one's value. Other keys and the order of the rest are
    kept; ``d`` itself is not changed.

    Args:
        d: A dict read from a file or a message.
        part: Which dict it is (a key of :data:`RENAMED_KEYS`; an unknown part has no renamed keys).

    Returns:
        A new dict with the current key names.
    """
    renames = RENAMED_KEYS.get(part, {})
    out: dict[str, Any] = {}
    for k, v in d.items():
        new = renames.get(k)
        if new is None:
            out[k] = v
        elif new not in d:
            out[new] = v
    return out


def _plain(v: Any) -> Any:
    if dataclasses.is_dataclass(v) and not isinstance(v, type):
        return {f.name: _plain(getattr(v, f.name)) for f in dataclasses.fields(v)}
    if isinstance(v, (tuple, list)):
        return [_plain(x) for x in v]
    if isinstance(v, dict):
        return {k: _plain(x) for k, x in v.items()}
    return v


class ModelConfig:
    """Mixin for a model-config dataclass: ``to_dict()`` and ``from_dict(d)``."""

    def to_dict(self) -> dict[str, Any]:
        """The config as JSON-ready types."""
        return _plain(self)

    @classmethod
    def from_dict(cls: type[C], d: Mapping[str, Any]) -> C:
        """The config from :meth:`to_dict` output; unknown keys are ignored, lists become tuples."""
        hints = typing.get_type_hints(cls)
        kw: dict[str, Any] = {}
        for f in dataclasses.fields(cls):
            if f.name not in d:
                continue
            v, t = d[f.name], hints.get(f.name)
            if isinstance(t, type) and issubclass(t, ModelConfig) and isinstance(v, Mapping):
                v = t.from_dict(v)
            elif isinstance(v, list):
                v = tuple(v)
            kw[f.name] = v
        return cls(**kw)
