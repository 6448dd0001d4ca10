"""``xen train interaction`` (Sec. 4.2); its flags are the box trainers' :func:`~xen_core.cli.options.add_box_train_args`.

``xen score interaction`` is the generic :mod:`xen_core.cli.score` (tracks alone, or frames with tracks).
"""
from __future__ import annotations

import argparse

from xen_core.cli import save_trained, set_threads
from xen_core.cli.options import add_box_trainer, box_train_options, load_clips
from xen_core.train_options import INTERACTION_DEFAULTS


def _train(args: argparse.Namespace) -> int:
    from xen_core.experts.interaction.model import InteractionConfig
    from xen_core.experts.interaction.train import train_interaction

    set_threads(args.threads)
    clips = load_clips(args, allow_mixed=True)
    cfg = InteractionConfig(tau_std=args.tau_std, latent_relu=args.latent_relu, input_norm=args.input_norm,
                            input_gain=args.input_gain)
    ck, hist = train_interaction(clips, cfg, box_train_options(args, clips))
    refs = hist["references"]
    save_trained(ck, args.output, f"{hist['n_train']} train / {hist['n_val']} val pair windows, {hist['steps']} "
                 f"steps, best validation loss {hist['best_val_loss']:.4f} (eq. im-loss; copy anchor "
                 f"{refs['copy_anchor']:.4f}, linear extrapolation {refs['linear_extrapolation']:.4f}), latent "
                 f"variance {hist['best']['latent_var']:.3g}")
    return 0


def add_train(sub: argparse._SubParsersAction) -> None:
    from xen_core.cli.defaults import INTERACTION_TAU_STD as TAU_STD

    p = add_box_trainer(sub, "interaction", "train the interaction expert (GRU-AE, Sec. 4.2) on normal tracks",
                        "Train the GRU-AE of the interaction expert on normal-traffic tracks and store its "
                        "calibration (KDE of its low-passed scores on the training clips).",
                        INTERACTION_DEFAULTS)
    p.add_argument("--tau-std", type=float, default=TAU_STD, help="lower bound of lambda_std in eq. (im-loss)")
    p.add_argument("--latent-relu", action="store_true",
                   help="ReLU after phi_z as Sec. 6 reads (it collapses on KITTI: training then stops with an error)")
    p.add_argument("--input-norm", choices=["anchor", "none"], default="anchor",
                   help="anchor: anchor-relative, scaled encoder inputs and decoder outputs (docs/interaction.md); "
                        "none: the paper's raw boxes")
    p.add_argument("--input-gain", type=float, default=10.0,
                   help="gain of the anchor-relative units (positions in lambda_h / gain)")
    p.set_defaults(func=_train)
