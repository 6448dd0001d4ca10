"""Defaults that ``--help`` shows, mirrored here so that building the parser imports no heavy module.

Building the ``xen`` parser must not import torch, scipy or numpy (``xen --help`` would take seconds):
the modules that own these values import them at module level. Each value is a copy of the
owner's constant; ``test/cli/test_cli_lazy.py`` checks every copy against its owner. The trainers'
defaults are not copied: ``xen train`` reads them from :mod:`xen_core.train_options`, which is light.
"""
from __future__ import annotations

#: = ``xen_core.scores.calibration.DEFAULT_ALPHA`` (confidence level of the thresholds, Sec. 5.1).
CALIBRATION_ALPHA = 0.95
#: = ``xen_core.scores.lowpass.LOWPASS_STARTS`` (zero state, the paper's, or steady state).
LOWPASS_STARTS = ("zero", "steady")
#: = ``xen_core.fusion.kalman.START_MODES``.
FUSION_START_MODES = ("all", "immediate")
#: = ``xen_core.eval.metrics.PROTOCOLS``.
METRIC_PROTOCOLS = ("realistic", "minmax")
#: = ``xen_core.experts.interaction.model.TAU_STD`` (lower bound of lambda_std, eq. (im-loss)).
INTERACTION_TAU_STD = 1e-3

#: = ``xen_core.inputs.track.METHODS`` / ``DEFAULT_METHOD`` (the trackers of the 'trackers' library).
TRACKER_METHODS = ("sort", "bytetrack", "ocsort", "botsort")
TRACKER_DEFAULT = "bytetrack"

#: (owner module, owner name, mirror name) for the consistency test.
MIRRORS = (
    ("xen_core.scores.calibration", "DEFAULT_ALPHA", "CALIBRATION_ALPHA"),
    ("xen_core.scores.lowpass", "LOWPASS_STARTS", "LOWPASS_STARTS"),
    ("xen_core.fusion.kalman", "START_MODES", "FUSION_START_MODES"),
    ("xen_core.inputs.track", "METHODS", "TRACKER_METHODS"),
    ("xen_core.inputs.track", "DEFAULT_METHOD", "TRACKER_DEFAULT"),
    ("xen_core.eval.metrics", "PROTOCOLS", "METRIC_PROTOCOLS"),
    ("xen_core.experts.interaction.model", "TAU_STD", "INTERACTION_TAU_STD"),
)
