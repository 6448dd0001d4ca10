"""``xen info``: parameters and FLOPs of every model next to the paper's Table 7."""
from __future__ import annotations

import argparse
import importlib
import json

#: Packages that expose ``describe() -> list[dict]`` (model, profile, params, flops, paper_params, paper_flops, note).
MODEL_PACKAGES = ["xen_core.experts.scene", "xen_core.experts.interaction", "xen_core.experts.behavior", "xen_core.baselines"]


def add_parser(sub: argparse._SubParsersAction) -> None:
    from xen_core.cli import add_command

    p = add_command(sub, "info", help="parameter counts and FLOPs of the models vs the paper's Table 7",
                    description="Build every model (no weights needed) and print its parameter count and\n"
                                "FLOPs per forward pass next to the paper's Table 7.")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=run)


def collect() -> list[dict]:
    rows: list[dict] = []
    for name in MODEL_PACKAGES:
        try:
            mod = importlib.import_module(name)
        except ModuleNotFoundError as e:
            if e.name == name:
                continue
            raise
        if hasattr(mod, "describe"):
            rows += mod.describe()
    return rows


def run(args: argparse.Namespace) -> int:
    from xen_core.complexity import format_count as _fmt

    rows = collect()
    if args.json:
        print(json.dumps(rows, indent=2))
        return 0
    print("FLOPs = multiply-accumulates per forward pass (batch 1), xen_core.complexity convention 'output' "
          "(Table 7's: transposed convolutions per output position, as thop; not x2)")
    print(f"{'model':<22} {'profile':<8} {'params':>9} {'paper':>9} {'FLOPs':>9} {'paper':>9}  note")
    for r in rows:
        print(f"{r['model']:<22} {r.get('profile') or '-':<8} {_fmt(r['params']):>9} {_fmt(r.get('paper_params')):>9} "
              f"{_fmt(r.get('flops')):>9} {_fmt(r.get('paper_flops')):>9}  {r.get('note', '')}")
    return 0
