r"""Streaming scene-expert scores :math:`s^{ffp}_t` and :math:`s^{str}_t` (Sec. 4.1).

Frame by frame at the model rate (:math:`I_1, I_2, \dots`):

* the flow provider gives :math:`f_{t-1}` (from :math:`I_{t-1}` to :math:`I_t`),
  computed at 384x672 and resized to the scene size with its values scaled
  (endnote 1); the depth provider gives :math:`d_t`;
* once the :math:`T_{ffp}-1` past flows :math:`f_{t-3:t-1}` exist (frame
  :math:`t = T_{ffp}`), OFP predicts :math:`\hat f_t`; STR reconstructs
  :math:`[\hat f_t, d_t]` and :math:`s^{str}_t = L_{str}` (eq. str-objective);
  FFP predicts :math:`\hat I_{t+1}` from :math:`[I_t, \hat f_t]`;
* at the next frame, :math:`s^{ffp}_{t+1} = 10\log_{10}\mathrm{MSE}(\hat I_{t+1}, I_{t+1})`
  on [0, 1] images: FFP scores from frame :math:`T_{ffp}+1`.

``xen score scene`` and the ROS node both call :meth:`SceneScorer.update`, so
online and offline scores are the same.

Inference runs OFP -> (STR, FFP) as one fixed-shape graph (:class:`SceneStep`;
the compiled backends run its form without channel ``Concat``, :mod:`xen_core.experts.scene.export`)
on a :mod:`xen_core.runtime` backend: ``runtime="auto"`` (the default of
:meth:`SceneScorer.from_checkpoint`) picks the fastest installed one
(OpenVINO, then ONNX Runtime, then eager torch), ``threads`` is its intra-op
thread budget (``docs/runtime.md``). Scores equal eager torch within float32
rounding (checked at load and by ``test/experts/test_scene_runtime.py``).
"""
from __future__ import annotations

import logging
import threading
from collections import deque
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import torch
from torch import nn

from xen_core import MODEL_RATE_HZ
from xen_core.scores.calibration import Calibration
from xen_core.checkpoint import Checkpoint, resolve_checkpoint
from xen_core.inputs.depth import DepthProvider, make_depth_provider
from xen_core.errors import XenError
from xen_core.inputs.frame import Frame
from xen_core.inputs.flow import FlowProvider, FlowStream, _check_rgb, make_flow_provider, resize_flow
from xen_core.experts.scene.losses import LAMBDA_D, LAMBDA_TV, neg_psnr, str_loss
from xen_core.experts.scene.export import SceneStepExport, step_check_inputs, step_inputs
from xen_core.experts.scene.model import SCENE_SIZE, T_FFP, SceneNets, profile_from_config
from xen_core.quantize import load_int8
from xen_core.runtime import Runtime, compile_module, resolve_runtime

log = logging.getLogger("xen.scene")
_fp_env = threading.local()


def flush_denormals_in_this_thread() -> None:
    """``torch.set_flush_denormal(True)`` once per thread: the FTZ/DAZ flags (MXCSR) are per thread, and a scorer
    may be built on one thread and updated on another (a lifecycle node configured in an executor worker)."""
    if not getattr(_fp_env, "flushed", False):
        torch.set_flush_denormal(True)
        _fp_env.flushed = True


#: Precisions of :meth:`SceneScorer.from_checkpoint`.
PRECISIONS = ("auto", "f32", "int8")


def int8_path(checkpoint: str | Path) -> Path:
    """The INT8 OpenVINO IR that belongs to a scene checkpoint: ``scene.pt`` -> ``scene.int8.xml`` (same folder)."""
    p = Path(checkpoint)
    return p.with_name(p.stem + ".int8.xml")


def scene_image(rgb: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """:math:`I_t` downscaled to ``size`` (area interpolation), uint8 HxWx3."""
    return cv2.resize(rgb, (size[1], size[0]), interpolation=cv2.INTER_AREA)


def image_tensor(img: np.ndarray) -> torch.Tensor:
    """uint8 HxWx3 (or NxHxWx3) -> float (N, 3, H, W) in [-1, 1] (Sec. 4.1)."""
    t = torch.from_numpy(np.ascontiguousarray(img))
    if t.ndim == 3:
        t = t.unsqueeze(0)
    return t.permute(0, 3, 1, 2).float() / 127.5 - 1.0


def flow_tensor(flows: np.ndarray) -> torch.Tensor:
    """(..., H, W, 2) pixels -> (N, 2k, H, W): k flows concatenated on channels, oldest first."""
    t = torch.from_numpy(np.ascontiguousarray(flows, dtype=np.float32))
    if t.ndim == 3:
        t = t.unsqueeze(0)
    if t.ndim == 4:  # (k, H, W, 2) -> one sample
        t = t.unsqueeze(0)
    n, k, h, w, _ = t.shape
    return t.permute(0, 1, 4, 2, 3).reshape(n, 2 * k, h, w)


class SceneFeatures:
    """Per-frame inputs of the scene networks: scene image, flow :math:`f_{t-1}`, disparity :math:`d_t`.

    Args:
        flow: Flow provider (working resolution, pixels).
        depth: Disparity provider.
        size: Scene resolution (H, W).
    """

    def __init__(self, flow: FlowProvider, depth: DepthProvider, size: tuple[int, int] = SCENE_SIZE) -> None:
        self.flow, self.depth, self.size = flow, depth, (int(size[0]), int(size[1]))
        self.flows = FlowStream(flow)

    def reset(self) -> None:
        self.flows.reset()

    def update(self, rgb: np.ndarray) -> tuple[np.ndarray, np.ndarray | None, np.ndarray]:
        """``rgb`` -> (image uint8 at size, flow f_{t-1} at size in px or None on the first frame, d_t).

        When the flow's working size is the scene size, the flow is computed on the scene image (one
        resize of the frame instead of two, and no resize of the flow).
        """
        img, flow = self.advance(rgb, image=True)
        return img, flow, self.depth.compute(rgb, flow, self.size)

    def advance(self, rgb: np.ndarray, image: bool = False) -> tuple[np.ndarray | None, np.ndarray | None]:
        """The flow f_{t-1} at size (px; None on the first frame), and the scene image when ``image`` (or when
        the flow is computed on it): what a frame that is not scored needs (the flow history of the next
        scored frame), without the disparity. Returns ``(image or None, flow or None)``."""
        _check_rgb(rgb)
        same = tuple(getattr(self.flow, "size", ())) == self.size
        img = scene_image(rgb, self.size) if (image or same) else None
        flow = self.flows.update(img if same else rgb)
        if flow is not None:
            flow = resize_flow(flow, self.size)  # endnote 1 (a no-op at the scene size)
        return img, flow


class SceneStep(nn.Module):
    r"""One inference step of the scene networks as one graph (what eager torch runs: the reference).

    ``(f_{t-3:t-1} (1, 2(T-1), H, W) px, I_t (1, 3, H, W) in [-1, 1], d_t (1, 1, H, W))``
    -> ``(\hat f_t, STR(s), FFP(I_t, \hat f_t) = \hat I_{t+1})`` with ``s = [\hat f_t, d_t]`` (the scorer
    forms ``s`` for the loss).
    """

    def __init__(self, nets: SceneNets) -> None:
        super().__init__()
        self.nets = nets

    def forward(self, flows: torch.Tensor, image: torch.Tensor,
                disp: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        fhat = self.nets.ofp(flows)
        s = torch.cat([fhat, disp], dim=1)
        return fhat, self.nets.str(s), self.nets.ffp(image, fhat)


class SceneScorer:
    """Streaming :math:`s^{ffp}` and :math:`s^{str}` of one clip at the model rate.

    Args:
        nets: Trained OFP/FFP/STR.
        config: The checkpoint config (size, t_ffp, model rate, providers, lambdas).
        calibration: The checkpoint's calibration of ``ffp`` and ``str``.
        flow: Flow provider (default: from ``config``).
        depth: Disparity provider (default: from ``config``).
        runtime: Inference backend of the networks: ``torch`` (eager, the default here and in training),
            ``auto`` (fastest installed), ``onnxruntime`` or ``openvino`` (:mod:`xen_core.runtime`).
            The backend is compiled from ``nets`` as they are now: build the scorer after training.
        threads: Thread budget of this scorer: intra-op threads of the backend (torch: ``torch.set_num_threads``;
            with a compiled backend torch, left with the losses, gets 1) and ``cv2.setNumThreads``
            (process-wide settings). None keeps the process settings.
        cache: Cache directory of the ONNX export (default ``$XEN_CACHE_DIR`` or ``~/.cache/xen/runtime``).
        int8: An INT8 OpenVINO IR of these networks (``scripts/quantize_scene.py``), used when ``runtime``
            resolves to ``openvino`` and the IR belongs to ``nets`` (:func:`xen_core.quantize.load_int8`);
            otherwise f32 (one log line). None: f32.
    """

    frame_inputs = ("image",)

    def __init__(self, nets: SceneNets, config: dict[str, Any], calibration: Calibration | None = None,
                 flow: FlowProvider | None = None, depth: DepthProvider | None = None, runtime: str = "torch",
                 threads: int | None = None, cache: str | Path | None = None,
                 int8: str | Path | None = None) -> None:
        # Subnormal floats (activations/weights below 1e-38) make CPU convolutions 5-10x slower;
        # flushing them to zero changes no score measurably. A per-thread flag: set here and in update().
        flush_denormals_in_this_thread()
        if threads is not None:
            if int(threads) < 1:
                raise XenError(f"threads must be >= 1, got {threads}")
            cv2.setNumThreads(int(threads))  # DIS and the resizes
        self.nets = nets.eval()
        self.config = config
        self.calibration = calibration if calibration is not None else Calibration()
        self.size = tuple(config.get("size", SCENE_SIZE))
        self.t_ffp = int(config.get("t_ffp", T_FFP))
        self.model_rate_hz = float(config.get("model_rate_hz", MODEL_RATE_HZ))
        self.lambda_d = float(config.get("lambda_d", LAMBDA_D))
        self.lambda_tv = float(config.get("lambda_tv", LAMBDA_TV))
        # s_str on the scale the checkpoint was calibrated with: "pixel" (the paper's sum / HW, losses.py);
        # a config without loss_reduction was trained and calibrated with the per-term element mean (batch 1
        # here: "mean"; docs/scene.md)
        self.str_reduction = "none" if config.get("loss_reduction", "mean") == "pixel" else "mean"
        self.features = SceneFeatures(flow or make_flow_provider(config.get("flow")),
                                      depth or make_depth_provider(config.get("depth")), self.size)
        step, inputs, key = SceneStep(self.nets), step_inputs(self.nets, self.size), f"scene|{self.nets.profile.name}"
        export = SceneStepExport(self.nets)  # what the compiled backends run (no channel Concat)
        rt: Runtime | None = None
        if int8 is not None and resolve_runtime(runtime) == "openvino":
            rt = load_int8(int8, export, inputs, threads, key)
        self.runtime: Runtime = rt or compile_module(step, inputs, runtime, threads, cache, extra_key=key,
                                                     check=step_check_inputs(self.nets, self.size), export=export)
        self.reset()

    @classmethod
    def from_checkpoint(cls, path: str | Path | None = None, raft_weights: str | Path | None = None,
                        midas_weights: str | Path | None = None, runtime: str = "auto",
                        threads: int | None = None, cache: str | Path | None = None,
                        precision: str = "auto") -> "SceneScorer":
        """Load a scene checkpoint (``None``: the shipped default ``xen_core/weights/scene.pt``).

        Args:
            path: Checkpoint file or None.
            raft_weights: Local RAFT weights, for a checkpoint trained with RAFT flow.
            midas_weights: Local MiDaS TorchScript, for a checkpoint trained with MiDaS.
            runtime: ``auto`` (default: the fastest installed backend), ``torch``, ``onnxruntime``, ``openvino``.
            threads: Thread budget (see the class); None keeps the process settings.
            cache: Cache directory of the ONNX export.
            precision: ``auto`` (the INT8 IR next to the checkpoint, :func:`int8_path`, when it exists and the
                runtime is OpenVINO; else f32), ``int8`` (the same, with a warning when it cannot be used) or
                ``f32``.
        """
        ckpt = resolve_checkpoint(path, "scene")
        return cls.from_loaded(ckpt, raft_weights, midas_weights, runtime, threads, cache, precision)

    @classmethod
    def from_loaded(cls, ckpt: Checkpoint, raft_weights: str | Path | None = None,
                    midas_weights: str | Path | None = None, runtime: str = "auto",
                    threads: int | None = None, cache: str | Path | None = None,
                    precision: str = "auto") -> "SceneScorer":
        """Build from an already loaded :class:`Checkpoint` (arguments as :meth:`from_checkpoint`)."""
        if precision not in PRECISIONS:
            raise XenError(f"unknown precision {precision!r}; expected one of {','.join(PRECISIONS)}")
        cfg = ckpt.config
        nets = build_nets(cfg)
        try:
            nets.load_state_dict(ckpt.state_dict)
        except RuntimeError as e:
            raise XenError(f"{ckpt.path}: weights do not fit the scene config "
                           f"({str(e).splitlines()[0][:160]})") from None
        flow = make_flow_provider(cfg.get("flow"), raft_weights)
        depth = make_depth_provider(cfg.get("depth"), midas_weights)
        int8 = None
        if precision != "f32" and ckpt.path is not None:
            int8 = int8_path(ckpt.path)
            if not int8.is_file():
                if precision == "int8":
                    log.warning("no INT8 model %s for %s: using f32", int8, ckpt.path)
                int8 = None
            elif precision == "int8" and resolve_runtime(runtime) != "openvino":
                log.warning("INT8 needs runtime openvino (got %s): using f32", resolve_runtime(runtime))
        return cls(nets, cfg, ckpt.calibration, flow, depth, runtime, threads, cache, int8)

    def reset(self) -> None:
        """Start a new clip."""
        self.features.reset()
        self._flows: deque[np.ndarray] = deque(maxlen=self.t_ffp - 1)
        self._pending: torch.Tensor | None = None  # \hat I_t predicted at t-1, in [-1, 1]
        self.frames = 0

    def update(self, frame: Frame, score: bool = True) -> dict[str, float | None]:
        """Score one model-rate frame from its RGB uint8 HxWx3 image (flow and disparity computed here).

        Args:
            frame: The frame.
            score: False on a frame that the expert's schedule does not score (registry ``period`` > 1,
                :func:`xen_core.experts.offline.scheduled_update`): only the flow is computed (the next
                scored frame's history) and the networks do not run; ``ffp`` still comes when the previous
                frame was scored (its prediction of this frame costs no network), ``str`` is None.

        Returns:
            ``{"ffp": s_ffp or None, "str": s_str or None}``; ``str`` from the
            T_ffp-th frame of the clip, ``ffp`` from the (T_ffp+1)-th.

        Raises:
            XenError: On a frame without an image, or one that is not RGB uint8 HxWx3.
        """
        if frame.image is None:
            raise XenError("the scene expert needs the frame's image")
        flush_denormals_in_this_thread()  # (also on the thread that updates, where it is not the one that built)
        if not score:
            img, flow = self.features.advance(frame.image, image=self._pending is not None)
            return self.step(img, flow, None)
        img, flow, disp = self.features.update(frame.image)
        return self.step(img, flow, disp)

    @torch.inference_mode()
    def step(self, img: np.ndarray | None, flow: np.ndarray | None,
             disp: np.ndarray | None) -> dict[str, float | None]:
        """One step from precomputed :class:`SceneFeatures` outputs (training calibration uses this).

        ``disp = None``: a frame that is not scored (``update(frame, score=False)``): no network run;
        ``img`` may then be None when no prediction of this frame is pending."""
        self.frames += 1
        out: dict[str, float | None] = {"ffp": None, "str": None}
        image = image_tensor(img) if img is not None else None
        if self._pending is not None and image is not None:
            # eq. (s_ffp): -PSNR on [0, 1] images
            out["ffp"] = float(neg_psnr((self._pending + 1) / 2, (image + 1) / 2)[0])
        if flow is not None:  # kept channels-first (2, H, W): each flow transposed once, not T-1 times
            self._flows.append(np.ascontiguousarray(np.asarray(flow, np.float32).transpose(2, 0, 1)))
        self._pending = None
        if disp is not None and len(self._flows) == self.t_ffp - 1:
            flows = np.concatenate(self._flows)[None]  # (1, 2(T-1), H, W), oldest first, as flow_tensor
            d = np.asarray(disp, np.float32)[None, None]
            fhat, rec, pred = self.runtime.run([flows, image.numpy(), d])
            s, rec = torch.cat([torch.from_numpy(fhat), torch.from_numpy(d)], dim=1), torch.from_numpy(rec)
            out["str"] = float(str_loss(rec, s, self.lambda_d, self.lambda_tv, reduction=self.str_reduction).reshape(-1)[0])
            self._pending = torch.from_numpy(pred)
        return out


def build_nets(cfg: dict[str, Any]) -> SceneNets:
    """The (untrained) networks a scene config describes."""
    return SceneNets(profile_from_config(cfg), int(cfg.get("t_ffp", T_FFP)), float(cfg.get("flow_scale", 10.0)),
                     residual=bool(cfg.get("residual", False)))  # a config without the key: the paper's outputs
