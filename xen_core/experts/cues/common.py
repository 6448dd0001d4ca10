"""What the weight-free cue scorers share: a checkpoint of config + calibration, no weights."""
from __future__ import annotations

from pathlib import Path
from typing import Any

from xen_core.scores.calibration import Calibration


class CueScorer:
    """Base of a weight-free scorer: ``from_checkpoint`` reads its config and calibration (or the defaults).

    Subclasses set ``expert`` (the registry name) and ``DEFAULTS`` (the config keys and their values) and
    implement ``reset()`` / ``update(frame)``.
    """

    expert = ""
    DEFAULTS: dict[str, Any] = {}

    def __init__(self, config: dict[str, Any] | None = None, calibration: Calibration | None = None) -> None:
        from xen_core.errors import XenError

        unknown = sorted(set(config or {}) - set(self.DEFAULTS))
        if unknown:
            raise XenError(f"{self.expert}: unknown config key(s) {', '.join(unknown)}; known: "
                           f"{', '.join(self.DEFAULTS)}")
        self.config = {**self.DEFAULTS, **(config or {})}
        self.calibration = calibration or Calibration()
        self.reset()

    @classmethod
    def from_checkpoint(cls, path: str | Path | None = None, **_: Any) -> "CueScorer":
        """The scorer of a checkpoint file (None: the shipped one, or the defaults when none is shipped)."""
        from xen_core.checkpoint import default_checkpoint_path, load_checkpoint

        if path is None and not default_checkpoint_path(cls.expert).is_file():
            return cls()
        ck = load_checkpoint(path if path is not None else default_checkpoint_path(cls.expert), cls.expert)
        return cls(ck.config, ck.calibration)

    def reset(self) -> None:  # pragma: no cover - abstract
        raise NotImplementedError
