"""Scoring many clips: serially in this process or in parallel on Ray actors, resumable, same scores either way.

``xen evaluate`` and ``xen calibrate --clips`` score each clip with every expert's streaming scorer
(:func:`xen_core.eval.evaluate.score_clip`). :func:`score_clips` runs that over a data set:

* **serial** (no ``workers``): in this process, with the scorers already loaded, as before; Ray is not
  imported;
* **parallel** (``workers=N``): N Ray actors, each loading the checkpoints once (``factory()``) with an
  intra-op thread budget of ``worker_threads``, each scoring one clip at a time; ``ray_address`` joins an
  existing cluster (``ray start --head``), else a local one is started for the run and shut down after.
  The actors are a :class:`WorkerPool`; ``xen evaluate`` keeps its pool up after the scoring and draws the
  report's per-clip plots on it too (:meth:`WorkerPool.map`), so that at data-set scale the driver's per-clip
  work does not serialise the run. Clips go to the workers longest first (their duration), so that no worker
  is left alone with a long clip at the end.

Either way a process scores one clip at a time with :func:`xen_core.eval.clip_job.score_one`.

**Tracks.** ``auto_tracks`` names the clips whose front-end tracks (detector + tracker, cached as
``xen_core.eval.datasets.add_auto_tracks`` caches them) are still to be made: the process that scores such a
clip makes them first (:class:`xen_core.eval.clip_job.FrontEnd`, its detector loaded once per process), so that
with workers the front-end runs on them too instead of serially in the driver. The tracks are the serial
front-end's, byte for byte.

Clips are independent and every scorer is reset at the start of a clip (``score_frames``), so a clip's scores
do not depend on which worker scored it, or after which clip: the result is the serial one, bit for bit, and
is returned in the order of ``clips`` whatever order the workers finish in.

**Resumable.** With a :class:`xen_core.eval.clip_cache.ClipStore`, each clip's raw scores are written the
moment they arrive, stamped with the scorers and the SHA-256 of their checkpoints (:mod:`xen_core.eval.clip_cache`).
With ``resume=True`` a clip whose file exists with the same stamp is read back instead of scored; a missing,
unreadable or stale (other stamp) file is scored again. A clip that fails (bad frames, a scorer error, a worker
that died) is reported with its error in :attr:`ScoringRun.failed` and does not stop the others.
"""
from __future__ import annotations

import os
import shutil
import signal
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Mapping, Sequence

from xen_core import MODEL_RATE_HZ
from xen_core.errors import XenError
from xen_core.eval.clip_cache import ClipStore
from xen_core.eval.clip_job import FrontEnd, error_line, process_info, score_one
from xen_core.scores.io import ClipScores

#: The optional extra that brings Ray (setup.py ``extras_require["scale"]``).
RAY_REQUIREMENT = "ray==2.61.0"
INSTALL_HINT = f"--workers needs Ray: pip install 'xen[scale]' (or pip install '{RAY_REQUIREMENT}')"
#: Object store of a local Ray instance: only clips (paths) and scores travel, so it stays small.
OBJECT_STORE_BYTES = 256 * 1024 ** 2


@dataclass
class ScoringRun:
    """What :func:`score_clips` did.

    Attributes:
        scores: ``{clip: raw ClipScores}`` of every clip that has scores, in the order of the input clips.
        failed: ``{clip: one-line error}`` of the clips that failed.
        scored: Clips scored in this run (the rest of ``scores`` came from the store).
        calibration: The scorers' calibrations merged (None when no scorer was loaded: all clips stored).
        seconds: Wall time of the scoring (loading the scorers of the workers included).
        load_seconds: Of ``seconds``, the wait for the scorers (serial: loading them here, when not given;
            workers: until the first actor has loaded them).
        frames_scored: Model-rate frames scored in this run.
        worker_threads: The intra-op thread budget of each Ray worker (None: serial).
        clips: ``{clip: {"tracks_made", "tracks_s", "detector_loaded", "scoring_s", "frames", "node", "host",
            "pid"}}`` of every clip scored in this run: whether its front-end tracks were made here, in how many
            seconds (0.0 when not; the detector's loading included when it was loaded for this clip), the seconds
            of its scoring, its model-rate frames, and the process that did both (``node``: the Ray node id, None
            in the serial path).
    """

    scores: dict[str, ClipScores]
    failed: dict[str, str] = field(default_factory=dict)
    scored: list[str] = field(default_factory=list)
    calibration: Any = None
    seconds: float = 0.0
    load_seconds: float = 0.0
    frames_scored: int = 0
    worker_threads: int | None = None
    clips: dict[str, dict[str, Any]] = field(default_factory=dict)

    @property
    def cached(self) -> list[str]:
        return [c for c in self.scores if c not in set(self.scored)]

    @property
    def tracks_made(self) -> list[str]:
        """Clips whose front-end tracks were made in this run (``auto_tracks`` of :func:`score_clips`)."""
        return [c for c, d in self.clips.items() if d["tracks_made"]]

    def nodes(self) -> dict[str, int]:
        """``{Ray node id: clips it scored}`` (the serial path: ``{"local": n}``)."""
        out: dict[str, int] = {}
        for d in self.clips.values():
            k = d["node"] or "local"
            out[k] = out.get(k, 0) + 1
        return out


def _last_line(e: BaseException) -> str:
    """The last non-empty line of an error's text (for a Ray error: the original exception)."""
    lines = [ln.strip() for ln in str(e).splitlines() if ln.strip()]
    return lines[-1] if lines else type(e).__name__


class ClipWorker:
    """The body of a Ray actor: loads the scorers once (``factory()``), then scores clips one at a time."""

    def __init__(self, factory: Callable[[], Mapping[str, Any]], threads: int | None) -> None:
        if threads:
            os.environ["OMP_NUM_THREADS"] = str(threads)
            import torch

            torch.set_num_threads(threads)
        self.scorers = dict(factory())
        self.front_end = FrontEnd()
        try:
            import ray

            node = ray.get_runtime_context().get_node_id()
        except Exception:  # noqa: BLE001 - built outside a Ray worker
            node = None
        self.where = process_info(node)

    def calibration(self):
        from xen_core.scores.calibration import merged_calibration

        return merged_calibration(s.calibration for s in self.scorers.values())

    def score(self, clip, names: Sequence[str] | None, model_rate_hz: float, tracks_rate: float | None = None):
        """Score one clip (first its front-end tracks at ``tracks_rate`` when given and missing)."""
        return score_one(self.scorers, clip, names, model_rate_hz, tracks_rate, self.front_end, self.where)

    def call(self, fn: Callable[[Any], Any], item: Any) -> Any:
        """``fn(item)`` in this worker (other per-clip work of a run, e.g. a plot: :meth:`WorkerPool.map`)."""
        return fn(item)


class _Progress:
    """One bar over clips: done (stored or scored), with running and failed in its postfix."""

    def __init__(self, total: int, done: int, desc: str, enabled: bool) -> None:
        from tqdm import tqdm

        self.bar = tqdm(total=total, initial=done, desc=desc, unit="clip", disable=not enabled, dynamic_ncols=True)
        self.running = self.failed = 0
        self.show()

    def show(self, refresh: bool = True) -> None:
        self.bar.set_postfix_str(f"running {self.running}, failed {self.failed}", refresh=refresh)

    def started(self) -> None:
        self.running += 1
        self.show(refresh=False)  # shown with the next update: one line per finished clip in a log

    def finished(self, ok: bool) -> None:
        self.running -= 1
        self.failed += not ok
        self.show(refresh=False)
        self.bar.update(1)

    def close(self) -> None:
        self.bar.close()


class _SigtermAsInterrupt:
    """SIGTERM raises KeyboardInterrupt while active (main thread only), so workers are cleaned up."""

    def __enter__(self):
        self.old = None
        try:
            self.old = signal.signal(signal.SIGTERM, self._raise)
        except ValueError:  # not the main thread
            pass
        return self

    @staticmethod
    def _raise(signum, frame):
        raise KeyboardInterrupt

    def __exit__(self, *exc):
        if self.old is not None:
            signal.signal(signal.SIGTERM, self.old)
        return False


def import_ray():
    """``ray``, or a one-line :class:`XenError` saying what to install."""
    try:
        import ray
    except ImportError:
        raise XenError(INSTALL_HINT) from None
    return ray


#: Intra-op threads per worker, locally and on a cluster: give one single-threaded worker per core. The scores
#: may depend on the thread budget in their last float32 bits (reductions split over threads), so one fixed
#: budget keeps a report the same bit for bit whatever the number of workers (docs/scale.md).
DEFAULT_WORKER_THREADS = 1


def score_clips(clips: Sequence[Any], *, scorers: Mapping[str, Any] | None = None,
                factory: Callable[[], Mapping[str, Any]] | None = None, workers: int | None = None,
                ray_address: str | None = None, worker_threads: int | None = None,
                store: ClipStore | None = None, resume: bool = False,
                experts_of: Mapping[str, Sequence[str]] | None = None, model_rate_hz: float = MODEL_RATE_HZ,
                progress: bool = True, desc: str = "score", pool: "WorkerPool | None" = None,
                auto_tracks: Mapping[str, float] | None = None) -> ScoringRun:
    """Score ``clips`` (``EvalClip``) serially or on ``workers`` Ray actors; see the module docstring.

    Args:
        clips: The clips, in report order (names unique).
        scorers: Loaded ``{name: scorer}`` for the serial path (else ``factory()`` is called here).
        factory: A picklable callable returning ``{name: scorer}``; each Ray actor calls it once.
        workers: Number of Ray actors; None or 0: serial, in this process, without importing Ray.
        ray_address: An existing Ray cluster (``HOST:PORT`` or ``auto``); None: a local one for this run.
        worker_threads: Intra-op thread budget per actor (default :data:`DEFAULT_WORKER_THREADS`).
        store: Where each clip's scores are written as they arrive (None: nowhere).
        resume: Read the clips whose stored file is present and current instead of scoring them.
        experts_of: ``{clip: scorer names}`` to run on that clip (default: all); a clip with none is skipped.
        model_rate_hz: Model rate in Hz.
        progress: The bar over clips (on stderr).
        desc: Its label.
        pool: A started :class:`WorkerPool` to score on (its actors stay up for other work of the caller,
            :meth:`WorkerPool.map`); implies parallel scoring, ``workers`` / ``ray_address`` / ``worker_threads``
            are the pool's.
        auto_tracks: ``{clip: model_rate_hz}`` of clips whose ``tracks`` file (the front-end's cache,
            :func:`xen_core.eval.datasets.defer_auto_tracks`) is made by the track front-end at that rate, when
            missing, by the process that scores the clip, just before scoring it (on a worker: its detector
            loaded once per actor).

    Raises:
        XenError: Duplicate clip names, a bad ``workers`` / ``worker_threads``, Ray missing.
    """
    names = [c.name for c in clips]
    if len(set(names)) != len(names):
        dup = sorted({n for n in names if names.count(n) > 1})
        raise XenError(f"clip names must be unique; repeated: {', '.join(dup[:5])}")
    if workers is not None and workers < 0:
        raise XenError(f"--workers must be >= 1, got {workers}")
    if worker_threads is not None and worker_threads < 1:
        raise XenError(f"--worker-threads must be >= 1, got {worker_threads}")
    if scorers is None and factory is None and pool is None:
        raise ValueError("score_clips needs scorers or a factory")
    t0 = time.perf_counter()
    got: dict[str, ClipScores] = {}
    todo = []
    for c in clips:
        use = None if experts_of is None else list(experts_of.get(c.name, ()))
        if use is not None and not use:
            continue
        old = store.load(c.name) if (store is not None and resume) else None
        if old is not None:
            got[c.name] = old
        else:
            todo.append((c, use, None if auto_tracks is None else auto_tracks.get(c.name)))
    run = ScoringRun({})
    bar = _Progress(len(todo) + len(got), len(got), desc, progress)
    try:
        with _SigtermAsInterrupt():
            if workers or pool is not None:
                _run_ray(todo, factory, workers or 0, ray_address, worker_threads, model_rate_hz, store, got, run, bar,
                         pool)
            elif todo or scorers is not None:
                from xen_core.scores.calibration import merged_calibration

                loaded = dict(scorers) if scorers is not None else dict(factory())
                run.calibration = merged_calibration(s.calibration for s in loaded.values())
                run.load_seconds = time.perf_counter() - t0
                front_end, where = FrontEnd(), process_info(None)
                for c, use, tracks_rate in todo:
                    bar.started()
                    _arrived(c, score_one(loaded, c, use, model_rate_hz, tracks_rate, front_end, where), store, got,
                             run, bar)
    finally:
        bar.close()
    run.scores = {n: got[n] for n in names if n in got}
    run.seconds = time.perf_counter() - t0
    return run


def _arrived(clip, result, store: ClipStore | None, got: dict, run: ScoringRun, bar: _Progress) -> None:
    if result[0] == "ok":
        scores = result[1]
        if store is not None:
            store.save(clip.name, scores)
        got[clip.name] = scores
        run.scored.append(clip.name)
        run.frames_scored += len(scores)
        run.clips[clip.name] = dict(result[2])
    else:
        run.failed[clip.name] = result[1]
        bar.bar.write(f"clip {clip.name} failed: {result[1]}")
    bar.finished(result[0] == "ok")


def _cost(item) -> float:
    """Estimated scoring cost of a ``(clip, names, tracks_rate)`` item: the clip's duration in seconds (its
    labelled frames over its rate; 0 when unknown)."""
    clip = item[0]
    try:
        return len(clip.labels.frames) / float(clip.fps)
    except (AttributeError, TypeError, ZeroDivisionError):
        return 0.0


def _absolute(clip):
    """The clip with absolute frame and track paths (a worker's working directory is not ours)."""
    import dataclasses

    change = {k: Path(getattr(clip, k)).resolve() for k in ("frames", "tracks")
              if isinstance(getattr(clip, k, None), (str, Path))}
    return dataclasses.replace(clip, **change) if change else clip


class WorkerPool:
    """N Ray actors (:class:`ClipWorker`) that load the scorers once and serve one run: the clips' scoring
    (:meth:`score`), then any other per-clip work of the report (:meth:`map`, e.g. the per-clip plots), so that
    the driver's own per-clip work does not become the bottleneck of a large data set.

    A context manager: entering starts a local Ray instance (or joins ``address``) and the actors; leaving
    kills the actors and shuts down the Ray instance it started.

    Args:
        factory: A picklable callable returning ``{name: scorer}`` (each actor calls it once).
        workers: Number of actors.
        address: An existing Ray cluster (``HOST:PORT`` or ``auto``); None: a local one.
        threads: Intra-op threads per actor (default :data:`DEFAULT_WORKER_THREADS`).
    """

    def __init__(self, factory: Callable[[], Mapping[str, Any]], workers: int, address: str | None = None,
                 threads: int | None = None) -> None:
        if workers < 1:
            raise XenError(f"--workers must be >= 1, got {workers}")
        self.factory, self.workers, self.address = factory, int(workers), address
        self.threads = threads or DEFAULT_WORKER_THREADS
        self.actors: list = []
        self._started = False
        self._tmp: str | None = None
        self._calibration_ref = None

    def __enter__(self) -> "WorkerPool":
        ray = self.ray = import_ray()
        if not ray.is_initialized():
            if self.address:
                ray.init(address=self.address, log_to_driver=False)
            else:
                self._tmp = tempfile.mkdtemp(prefix="xen-ray-")
                ray.init(num_cpus=self.workers * self.threads, include_dashboard=False, log_to_driver=False,
                         _temp_dir=self._tmp, object_store_memory=OBJECT_STORE_BYTES)
            self._started = True
        try:
            remote = ray.remote(num_cpus=self.threads, max_restarts=1, max_task_retries=0)(ClipWorker)
            self.actors = [remote.remote(self.factory, self.threads) for _ in range(self.workers)]
            self._calibration_ref = self.actors[0].calibration.remote()
        except BaseException:
            self.__exit__(None, None, None)
            raise
        return self

    def __exit__(self, *exc) -> bool:
        for a in self.actors:
            try:
                self.ray.kill(a)
            except Exception:  # noqa: BLE001 - already gone
                pass
        self.actors = []
        if self._started:
            self.ray.shutdown()
            self._started = False
        if self._tmp is not None:
            shutil.rmtree(self._tmp, ignore_errors=True)
            self._tmp = None
        return False

    def calibration(self):
        """The scorers' merged calibration (waits for the first actor to load them).

        Raises:
            XenError: The workers could not load the scorers.
        """
        try:
            return self.ray.get(self._calibration_ref)
        except self.ray.exceptions.RayError as e:
            raise XenError(f"the workers could not load the scorers: {_last_line(e)}") from None

    def _dispatch(self, items: Sequence[Any], call: Callable, done: Callable) -> None:
        """Run ``call(actor, item) -> ObjectRef`` for every item, one per idle actor, in the order given;
        ``done(index, result_or_RayError)`` as each finishes."""
        queue = iter(enumerate(items))
        inflight: dict = {}

        def submit(actor) -> None:
            nxt = next(queue, None)
            if nxt is not None:
                inflight[call(actor, nxt[1])] = (actor, nxt[0])

        for a in self.actors:
            submit(a)
        while inflight:
            ready, _ = self.ray.wait(list(inflight), num_returns=1)
            actor, i = inflight.pop(ready[0])
            try:
                result = self.ray.get(ready[0])
            except self.ray.exceptions.RayError as e:  # the actor died (it is restarted once) or the task was lost
                result = e
            done(i, result)
            submit(actor)

    def score(self, todo, model_rate_hz: float, store: ClipStore | None, got: dict, run: ScoringRun,
              bar: _Progress) -> None:
        """Score ``todo`` (``(clip, names, tracks_rate)`` items) into ``got`` / ``run``, the longest clips first, so
        that no worker is left with a long clip at the end while the others idle (the caller restores the clips'
        order).

        Raises:
            XenError: The workers could not load the scorers.
        """
        run.worker_threads = self.threads
        t = time.perf_counter()
        run.calibration = self.calibration()
        run.load_seconds = time.perf_counter() - t
        items = [(_absolute(c), use, tracks_rate) for c, use, tracks_rate in sorted(todo, key=_cost, reverse=True)]

        def call(actor, item):
            bar.started()
            return actor.score.remote(item[0], item[1], model_rate_hz, item[2])

        def done(i, result):
            if isinstance(result, Exception):
                result = ("error", error_line(result), "")
            _arrived(items[i][0], result, store, got, run, bar)

        self._dispatch(items, call, done)

    def map(self, fn: Callable[[Any], Any], items: Sequence[Any]) -> list:
        """``[fn(item) for item in items]`` on the actors (``fn`` picklable), in the order of ``items``.

        Raises:
            XenError: ``fn`` failed on an item (its error, one line).
        """
        items = list(items)
        out: list = [None] * len(items)
        errors: list[str] = []

        def done(i, result):
            if isinstance(result, Exception):
                errors.append(_last_line(result))
            else:
                out[i] = result

        self._dispatch(items, lambda actor, item: actor.call.remote(fn, item), done)
        if errors:
            raise XenError(f"{len(errors)} of {len(items)} worker call(s) failed: {errors[0]}")
        return out


def _run_ray(todo, factory, workers: int, address: str | None, threads: int | None, model_rate_hz: float,
             store: ClipStore | None, got: dict, run: ScoringRun, bar: _Progress, pool: WorkerPool | None = None) -> None:
    if pool is not None:
        pool.score(todo, model_rate_hz, store, got, run, bar)
        return
    if factory is None:
        raise ValueError("--workers needs a scorer factory (the actors load their own scorers)")
    with WorkerPool(factory, min(workers, max(1, len(todo))), address, threads) as own:
        own.score(todo, model_rate_hz, store, got, run, bar)
