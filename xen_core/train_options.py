"""The one trainer contract: :class:`TrainOptions`, the options every trainer takes, and each trainer's defaults.

Every ``train_*`` of xen takes its data, its model config and a :class:`TrainOptions` (or the same fields as
keywords), trains through :func:`xen_core.training.fit` and returns ``(checkpoint, history)``. A field left None
gets the trainer's default, one :class:`TrainOptions` here per trainer (``*_DEFAULTS``); ``xen train`` shows and
uses the same objects. This module imports nothing heavy, so that building the ``xen`` parser stays cheap.
"""
from __future__ import annotations

from dataclasses import dataclass, fields, replace
from typing import Any, Mapping

from xen_core.config import MODEL_RATE_HZ


@dataclass
class TrainOptions:
    """The options every trainer shares (``train_scene``, ``train_image``, ``train_interaction``,
    ``train_behavior``, ``train_fol``), one place for their meaning.

    A trainer takes ``options`` and/or the same names as keywords (``train_interaction(clips, epochs=3)``);
    a field left None gets the trainer's default (its ``*_DEFAULTS``: Table 8's batch size and learning rate,
    its epochs).

    Attributes:
        epochs: Passes over the training samples (the scene expert: of its FFP stage).
        max_steps: Stop after this many optimiser steps (tests, smoke runs), whatever ``epochs`` (the scene
            expert: per stage).
        batch_size: Samples per optimiser step.
        lr: Adam learning rate (no weight decay, Sec. 6).
        val_fraction: Fraction of the clips held out for validation (seeded, whole clips; a fraction of the
            samples when there are fewer than 3 clips). The scene expert and the image baselines hold out
            the last clip instead (or the last 15% of the only clip) and do not read it.
        seed: Seeds the split, the initialisation and the shuffling.
        model_rate_hz: Model rate in Hz (None: the model config's).
        fps: Input frame rate of the clips (None: each clip's own); the frame trainers read each source's own.
        progress: tqdm bars and one line per epoch.
        meta: Extra checkpoint meta (command, data, licence).
    """

    epochs: int | None = None
    max_steps: int | None = None
    batch_size: int | None = None
    lr: float | None = None
    val_fraction: float = 0.15
    seed: int = 0
    model_rate_hz: float | None = None
    fps: float | None = None
    progress: bool = True
    meta: dict | None = None

    @classmethod
    def resolve(cls, options: "TrainOptions | None", overrides: Mapping[str, Any],
                defaults: "TrainOptions") -> "TrainOptions":
        """``options`` (default: all defaults) with the keyword ``overrides``, and the trainer's ``defaults``
        for the fields still None.

        Raises:
            TypeError: An override that is not an option (as for an unknown keyword argument).
        """
        names = [f.name for f in fields(cls)]
        bad = sorted(set(overrides) - set(names))
        if bad:
            raise TypeError(f"unknown training option(s) {', '.join(bad)} (known: {', '.join(names)})")
        opts = replace(options or cls(), **overrides)
        return replace(opts, **{k: getattr(defaults, k) for k in names if getattr(opts, k) is None})


#: The scene expert (Table 8: batch 4, lr 2e-4, both stages); ``epochs`` is its FFP stage's.
SCENE_DEFAULTS = TrainOptions(epochs=6, batch_size=4, lr=2e-4, model_rate_hz=MODEL_RATE_HZ)
#: Epochs of the scene expert's STR stage.
SCENE_EPOCHS_STR = 10
#: The image baselines, Conv-AE and AnoPred: Table 8's FFP batch and lr (AnoPred's original lr too).
IMAGE_DEFAULTS = TrainOptions(epochs=10, batch_size=4, lr=2e-4, model_rate_hz=MODEL_RATE_HZ)
#: The interaction expert (Table 8); the model rate is its config's.
INTERACTION_DEFAULTS = TrainOptions(epochs=10, batch_size=64, lr=2e-4)
#: The behavior expert (Table 8); the model rate is its config's.
BEHAVIOR_DEFAULTS = TrainOptions(epochs=5, batch_size=16, lr=5e-4)
#: FOL: the behavior expert's network and samples, so its batch and lr, at the model rate.
FOL_DEFAULTS = replace(BEHAVIOR_DEFAULTS, model_rate_hz=MODEL_RATE_HZ)
