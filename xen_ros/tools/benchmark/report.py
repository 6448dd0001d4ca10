"""How the bench reports its rows: percentiles of timings, the results as Markdown and the latency plot."""
from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np


def pct(values, q: float) -> float:
    """The ``q``-th percentile of ``values`` (NaN when there is none)."""
    v = np.asarray(values, dtype=float)
    return float(np.percentile(v, q)) if len(v) else math.nan


def plot_latency(report: dict[str, Any], path: Path, target_ms: float = 200.0) -> bool:
    """The end-to-end latency of every graph row as a distribution (empirical CDF, image stamp ->
    ``/anomaly_score``), with the ``target_ms`` line (the 200 ms end-to-end target) and each row's share of
    fused frames fresh from every expert.
    Returns False when there is no graph row."""
    rows = [(prof, g) for prof, e in report["profiles"].items() for g in e["graph"] if g.get("latency_ms")]
    if not rows:
        return False
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 4.5))
    for prof, g in rows:
        lat = np.sort(np.asarray(g["latency_ms"], float))
        ax.step(lat, np.arange(1, len(lat) + 1) / len(lat), where="post",
                label=f"{prof}, {g['mode']}, {g['input']}, {g['rate_hz']:g} Hz: p99 {pct(lat, 99):.0f} ms, "
                      f"{100 * g.get('all_fresh_fraction', 0):.1f} % fresh")
    ax.axvline(target_ms, color="k", ls="--", lw=1, label=f"target p99 {target_ms:g} ms")
    ax.set_xlabel("end-to-end latency, image stamp -> /anomaly_score (ms)")
    ax.set_ylabel("fraction of fused frames")
    ax.set_ylim(0, 1.01)
    ax.grid(alpha=0.3)
    ls = report.get("load_start") or {}
    ax.set_title(f"xen bench {report['time']}, load {ls.get('per_core', float('nan')):.2f} per core at the start",
                 fontsize=9)
    ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def _f(v: float, nd: int = 1) -> str:
    return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.{nd}f}"


def _config(g: dict[str, Any]) -> str:
    """``scene: openvino/1 thread/period 1; ...`` of one graph row."""
    parts = []
    for n, c in sorted(g.get("config", {}).items()):
        bits = [c[k] if k == "runtime" else f"{k} {c[k]}" for k in ("runtime", "threads", "period", "period_wait",
                                                                     "max_wait") if k in c]
        if bits:
            parts.append(f"{n.removesuffix('_expert')}: {'/'.join(bits)}")
    if g.get("executor_threads"):
        parts.append(f"executor: {g['executor_threads']} thread{'s' if g['executor_threads'] > 1 else ''}")
    return "; ".join(parts) or "-"


def markdown(report: dict[str, Any]) -> str:
    """The results of :func:`xen_ros.tools.benchmark.run_bench` as Markdown: the machine and its load, the models'
    sizes, then per scene profile the offline and the graph tables."""
    m = report["machine"]
    lines = []
    ls = report.get("load_start")
    if ls and ls.get("warning"):
        lines += [f"> **WARNING: NOT A QUIET MACHINE.** {ls['warning']}. Do not quote these numbers as the speed "
                  "of xen.", ""]
    load = ""
    if ls:
        le = report.get("load_end") or {}
        load = (f" Load average at the start {' '.join(f'{v:.2f}' for v in ls['loadavg'])} "
                f"({ls['per_core']:.2f} per core), at the end "
                f"{' '.join(f'{v:.2f}' for v in le.get('loadavg', []))}.")
    lines += [f"Machine: {m['cpu']}, {m['cores']} cores, Python {m['python']}; {report['time']}.{load}", ""]
    lines += ["| model | profile | params | paper params | FLOPs | paper FLOPs |", "|---|---|---|---|---|---|"]
    from xen_core.complexity import format_count as _fmt

    for r in report["models"]:
        lines.append(f"| {r['model']} | {r.get('profile') or '-'} | {_fmt(r['params'])} | {_fmt(r.get('paper_params'))} "
                     f"| {_fmt(r.get('flops'))} | {_fmt(r.get('paper_flops'))} |")
    for prof, e in report["profiles"].items():
        lines += ["", f"### Profile `{prof}`", "", "Offline scoring (one process, 640x480):", "",
                  "| stage | runtime | threads | p50 ms | p99 ms | frames/s |", "|---|---|---|---|---|---|"]
        for k, v in e["offline"].items():
            lines.append(f"| {k} | {v.get('runtime', '-')} | {v.get('threads', '-')} | "
                         f"{_f(v['p50_ms'], 2 if 'speed-up' in k else 1)} | "
                         f"{_f(v['p99_ms'])} | {_f(v['fps'])} |")
        lines += ["", "Graph (live 640x480 input, model rate 10 Hz; 'fresh' = every fused column has a fresh score,"
                      " a slow expert's stays fresh for its period; warm-up = the fused frames before the first with"
                      " every expert fresh (history the experts need, 10 frames in lockstep), counted in every"
                      " total; fusion: compute / wait for the slowest expert):",
                  "",
                  "| mode | profile | input | rate | runtime/threads/period | e2e p50 ms | e2e p99 ms | fused / expected "
                  "| all 4 this frame | all 4 fresh | warm-up frames | all 4 fresh after warm-up | dropped "
                  "| total peak RSS MB | node: compute wall p50/p99 ms, CPU p50 ms; process: CPU %, peak RSS MB, busy "
                  "threads (name, % of a core) |",
                  "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for g in e["graph"]:
            nodes = "; ".join(f"{n}: {_f(v['compute_p50_ms'])}/{_f(v['compute_p99_ms'])}, CPU {_f(v.get('cpu_p50_ms'))}"
                              + (f" (wait {_f(v['wait_p50_ms'])}/{_f(v['wait_p99_ms'])})" if "wait_p50_ms" in v else "")
                              + f", {_f(v['cpu_percent'], 0)}%, {_f(v['peak_rss_mb'], 0)}"
                              + (f", {len(v['busy_threads'])} of {v['threads']} threads busy ("
                                 + ", ".join(f"{n} {c:.0f}%" for n, c in v["busy_threads"]) + ")"
                                 if v.get("threads") else "")
                              for n, v in sorted(g["nodes"].items()))
            lines.append(f"| {g.get('mode', '')} | {g.get('run_profile', 'none')} | {g.get('input', 'video + boxes')} "
                         f"| {g['rate_hz']:g} Hz | {_config(g)} | {_f(g['latency_p50_ms'])} | {_f(g['latency_p99_ms'])} | "
                         f"{g['fused']}/{g['expected_model_frames']} | {g['fused_with_all_experts']} "
                         f"({100 * g.get('all_experts_fraction', 0):.0f}%) | {g.get('fused_with_all_fresh', '-')} "
                         f"({100 * g.get('all_fresh_fraction', 0):.0f}%) | {g.get('warmup_frames', '-')} | "
                         f"{g.get('fused_with_all_fresh_after_warmup', '-')}/{g.get('fused_after_warmup', '-')} "
                         f"({100 * g.get('all_fresh_fraction_after_warmup', 0):.0f}%"
                         + "".join(f"; not fresh: {', '.join(f'{c} {n}' for c, n in nf.items() if n)}"
                                   for nf in [g.get("not_fresh_after_warmup") or {}] if any(nf.values()))
                         + ") | "
                         f"{g['dropped']} ({100 * g['drop_ratio']:.0f}%) | "
                         f"{_f(g.get('total_peak_rss_mb'), 0)} | {nodes} |")
    return "\n".join(lines) + "\n"
