"""``xen bench``: measured speed of the experts and of the whole graph, from one run.

What it measures, for each scene profile (``edge`` = the shipped checkpoint,
``paper`` = the Table-7-sized widths with untrained weights, for timing only):

* offline scoring throughput per expert and per baseline (frames per second,
  and p50/p99 ms per ``update``) on 640x480 frames of the bundled clip; first the scene expert on its
  shipped runtime against eager torch in a fresh process, frame by frame in turn, twice: with glibc's malloc
  defaults (eager torch page-faults in its activations, as a process that runs only it does), then with the
  malloc thresholds fixed (eager torch's best case: :func:`scene_vs_eager`);
* the graph, as ``xen run`` starts it, fed live by a driver process at 10 Hz
  and 30 Hz (640x480 ``rgb8`` images + box clouds, wall-clock stamps): the
  end-to-end latency from the image stamp to ``/anomaly_score`` arriving at
  the driver (p50/p99), frames dropped (model-rate frames published minus
  fused scores received), per-node compute time per frame (wall p50/p99 and thread CPU p50 from each
  node's ``/diagnostics``: wall minus CPU is contention, not cost), CPU percent per second of input (the
  CPU seconds of the feed and the drain after it over the feed's duration), peak RSS and the busy threads
  (name, share of a core) per process (``/proc``);
* the parameters and FLOPs of every model next to the paper's Table 7.

* with ``tracker``: the graph with the tracker node (``xen run --tracker``), fed
  images only ("video only"): the boxes come from the detector + tracker.

Every row says the runtime, threads and period (model-rate frames per score) each expert used (read from
its ``/diagnostics``) and the ``xen run`` profile (``--run-profiles``; ``edge2`` = the 2-core thread budgets
of :mod:`xen_ros.tools.profiles`). A frame counts as "fresh from every expert" when the fusion state's
``fresh`` lists every fused column (a slow expert's score stays fresh for its period). The fusion node's
``compute`` is its own work per frame (filter, alarm, publishing); its ``wait`` is the time from a frame's
first score to its fused output (the alignment waiting for the slowest expert).

The live input starts once every node reports lifecycle state ``active`` in ``/diagnostics`` (weights
loaded, the scene's runtime compiled and checked, spinning), plus 3 s; ``ready_after_s`` is that wait. The
first fused frames are still a warm-up of the experts themselves (the scene needs T_ffp - 1 flows, the behavior
expert a whole horizon): ``warmup_frames`` counts the fused frames before the first with every expert fresh,
and "after warm-up" columns stand beside the totals, which include them.

**A quiet machine**: the numbers mean something only when nothing else runs. :func:`check_load` refuses to
start when the 1-minute load average is above :data:`LOAD_LIMIT_PER_CORE` per core, or, with
``allow_load``, writes a loud warning at the top of the results; the load at the start and at the end is in
every results file.

Everything is reported as percentiles and ratios of one run; nothing here
asserts a time. Results go to ``bench/results/<stamp>.json`` and ``.md``, and the latency distribution of every graph
row to ``<stamp>.png`` (:func:`plot_latency`).

The package, one job a module: :mod:`~xen_ros.tools.benchmark.suite` (:func:`run_bench`, the whole run and its
results files), :mod:`~xen_ros.tools.benchmark.inputs` (the frames, the ``paper`` checkpoint, the params file),
:mod:`~xen_ros.tools.benchmark.offline` (the offline timings), :mod:`~xen_ros.tools.benchmark.driver` (a live
graph row, :func:`graph_run`), :mod:`~xen_ros.tools.benchmark.system` (the load check, ``/proc``) and
:mod:`~xen_ros.tools.benchmark.report` (percentiles, Markdown, the plot). The names imported here are its public
API, for ``xen bench`` and the scripts of ``bench/``.
"""
from xen_ros.tools.benchmark.driver import graph_run
from xen_ros.tools.benchmark.inputs import FRAME_SIZE, demo_frames, paper_scene_checkpoint, params_for
from xen_ros.tools.benchmark.offline import (fix_malloc_thresholds, offline_throughput, scene_vs_eager,
                                             scene_vs_eager_fresh, timed_updates)
from xen_ros.tools.benchmark.report import markdown, pct, plot_latency
from xen_ros.tools.benchmark.suite import run_bench
from xen_ros.tools.benchmark.system import LOAD_LIMIT_PER_CORE, busy_threads, check_load, load_average, machine

__all__ = ["FRAME_SIZE", "LOAD_LIMIT_PER_CORE", "busy_threads", "check_load", "demo_frames", "fix_malloc_thresholds",
           "graph_run", "load_average", "machine", "markdown", "offline_throughput", "paper_scene_checkpoint",
           "params_for", "pct", "plot_latency", "run_bench", "scene_vs_eager", "scene_vs_eager_fresh",
           "timed_updates"]
