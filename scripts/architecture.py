#!/usr/bin/env python3
"""The import graph of xen, from the code: the layering rules and the picture in ``docs/architecture.md``.

An AST scan of every module of ``xen_core`` and ``xen_ros`` (module-level and function-local imports alike:
a lazy import is still a dependency; ``if TYPE_CHECKING:`` imports are left out, they never run). A *unit*
is a top-level subpackage or module (``xen_core.scores``, ``xen_core.checkpoint``, ``xen_ros.tools``); the
graph has an arrow ``a --> b`` when a module of ``a`` imports one of ``b``.

Rules (``test/test_architecture.py`` enforces them; :func:`violations` lists what breaks them):

* no module of ``xen_core`` imports ``xen_ros`` (the core is ROS-free);
* ``xen_core.scores`` (the score maths: CSV, calibration, low-pass) imports only ``xen_core.inputs``,
  ``xen_core.errors``, ``xen_core.config``, the package root's constants (``xen_core.MODEL_RATE_HZ``) and
  third-party libraries;
* no import cycle between units.

Usage::

    python scripts/architecture.py            # rewrite the picture in docs/architecture.md
    python scripts/architecture.py --check    # exit 1 when the committed picture is stale or a rule breaks
"""
from __future__ import annotations

import argparse
import ast
import sys
import warnings
from pathlib import Path
from typing import Iterable, Iterator

REPO = Path(__file__).resolve().parents[1]
PACKAGES = ("xen_core", "xen_ros")
DOC = REPO / "docs" / "architecture.md"
BEGIN = "<!-- BEGIN architecture.py: generated, do not edit -->"
END = "<!-- END architecture.py -->"

#: What ``xen_core.scores`` may import of xen (besides itself).
SCORES_ALLOWED = ("xen_core.inputs", "xen_core.errors", "xen_core.config")

#: Units every layer may import (the package root's constants, ``XenError``): their arrows are left out of the
#: picture (they would point from every box) and counted in its text.
UBIQUITOUS = ("xen_core", "xen_core.errors")

#: The layers of the picture, bottom-up (a unit not listed lands in the "other" row).
LAYERS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("foundation", ("xen_core.config", "xen_core.nn", "xen_core.runtime", "xen_core.quantize",
                    "xen_core.complexity", "xen_core.checkpoint")),
    ("inputs and score maths", ("xen_core.inputs", "xen_core.scores")),
    ("models", ("xen_core.experts", "xen_core.baselines", "xen_core.fusion", "xen_core.training",
                "xen_core.overlay", "xen_core.examples")),
    ("pipeline", ("xen_core.eval", "xen_core.calibrate")),
    ("core CLI", ("xen_core.cli",)),
    ("ROS", ("xen_ros.messages", "xen_ros.nodes", "xen_ros.tools", "xen_ros.commands", "xen_ros.cli",
             "xen_ros")),
)


def modules(root: Path = REPO) -> Iterator[tuple[str, Path]]:
    """``(dotted module name, path)`` of every ``.py`` file of the packages."""
    for pkg in PACKAGES:
        for p in sorted((root / pkg).rglob("*.py")):
            parts = list(p.relative_to(root).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts.pop()
            yield ".".join(parts), p


def _type_checking_block(node: ast.AST) -> bool:
    t = getattr(node, "test", None)
    return isinstance(node, ast.If) and (
        (isinstance(t, ast.Name) and t.id == "TYPE_CHECKING")
        or (isinstance(t, ast.Attribute) and t.attr == "TYPE_CHECKING"))


def imports_of(name: str, path: Path) -> set[str]:
    """The xen modules ``name`` (at ``path``) imports, absolute (relative imports resolved)."""
    with warnings.catch_warnings():  # a module's own SyntaxWarnings are not ours to report
        warnings.simplefilter("ignore")
        tree = ast.parse(path.read_text(), str(path))
    is_pkg = path.name == "__init__.py"
    out: set[str] = set()

    def visit(node: ast.AST) -> None:
        for child in ast.iter_child_nodes(node):
            if _type_checking_block(child):
                for sub in child.orelse:  # the else branch runs
                    visit(sub)
                continue
            if isinstance(child, ast.Import):
                out.update(a.name for a in child.names)
            elif isinstance(child, ast.ImportFrom):
                if child.level:
                    base = name.split(".") if is_pkg else name.split(".")[:-1]
                    base = base[: len(base) - (child.level - 1)]
                    mod = ".".join(base + ([child.module] if child.module else []))
                else:
                    mod = child.module or ""
                out.add(mod)
                # ``from pkg import sub`` imports the submodule sub when there is one
                out.update(f"{mod}.{a.name}" for a in child.names if a.name != "*")
            visit(child)

    visit(tree)
    return {m for m in out if m.split(".")[0] in PACKAGES}


def unit(module: str) -> str:
    """The top-level subpackage or module of ``module`` (``xen_core.scores.io`` -> ``xen_core.scores``)."""
    return ".".join(module.split(".")[:2])


def module_graph(root: Path = REPO) -> dict[str, set[str]]:
    """``{module: the xen modules it imports that exist}`` (names that are attributes, not modules, dropped)."""
    mods = dict(modules(root))
    graph = {}
    for name, path in mods.items():
        deps = set()
        for m in imports_of(name, path):
            while m and m not in mods:  # ``from xen_core.scores.io import ClipScores`` -> xen_core.scores.io
                m = m.rpartition(".")[0]
            if m and m != name:
                deps.add(m)
        graph[name] = deps
    return graph


def unit_graph(graph: dict[str, set[str]]) -> dict[str, set[str]]:
    """The module graph folded onto units (self-arrows dropped)."""
    out: dict[str, set[str]] = {}
    for m, deps in graph.items():
        u = unit(m)
        out.setdefault(u, set()).update(unit(d) for d in deps if unit(d) != u)
    return out


def cycles(g: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one node (Tarjan), each sorted; sorted."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out: list[list[str]] = []

    def strong(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(g.get(v, ())):
            if w not in index:
                strong(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    sys.setrecursionlimit(max(10000, sys.getrecursionlimit()))
    for v in sorted(g):
        if v not in index:
            strong(v)
    return sorted(out)


def violations(graph: dict[str, set[str]] | None = None) -> list[str]:
    """Every break of the layering rules, one line each (empty when the code keeps them)."""
    graph = module_graph() if graph is None else graph
    out = []
    for m, deps in sorted(graph.items()):
        if m.startswith("xen_core"):
            out += [f"{m} imports {d} (xen_core must not import xen_ros)" for d in sorted(deps)
                    if d.startswith("xen_ros")]
        if unit(m) == "xen_core.scores":
            out += [f"{m} imports {d} (xen_core.scores may import only {', '.join(SCORES_ALLOWED)})"
                    for d in sorted(deps) if unit(d) not in ("xen_core.scores", *SCORES_ALLOWED)]
    out += [f"import cycle between {' , '.join(c)}" for c in cycles(unit_graph(graph))]
    return out


def _node_id(u: str) -> str:
    return u.replace(".", "_")


def _label(u: str) -> str:
    return u.split(".", 1)[1] if "." in u else f"{u} (root)"


def mermaid(ug: dict[str, set[str]]) -> str:
    """The unit graph as a Mermaid ``flowchart`` (bottom-up layers as subgraphs), without :data:`UBIQUITOUS`."""
    ug = {u: {d for d in ds if d not in UBIQUITOUS} for u, ds in ug.items() if u not in UBIQUITOUS}
    placed = set()
    lines = ["flowchart BT"]
    for title, units in LAYERS:
        present = [u for u in units if u in ug]
        if not present:
            continue
        lines.append(f'  subgraph {_node_id(title.replace(" ", "_"))}["{title}"]')
        lines += [f'    {_node_id(u)}["{_label(u)}"]' for u in present]
        lines.append("  end")
        placed.update(present)
    rest = sorted(u for u in ug if u not in placed)
    if rest:
        lines.append('  subgraph other["other"]')
        lines += [f'    {_node_id(u)}["{_label(u)}"]' for u in rest]
        lines.append("  end")
    for u in sorted(ug):
        lines += [f"  {_node_id(u)} --> {_node_id(d)}" for d in sorted(ug[u])]
    return "\n".join(lines)


def section(graph: dict[str, set[str]] | None = None) -> str:
    """The generated part of ``docs/architecture.md`` (between the markers, markers included)."""
    graph = module_graph() if graph is None else graph
    ug = unit_graph(graph)
    n_edges = sum(len(v) for v in ug.values())
    n_hidden = sum(len(v & set(UBIQUITOUS)) for u, v in ug.items() if u not in UBIQUITOUS)
    broken = violations(graph)
    rules = ("all three layering rules hold" if not broken
             else f"{len(broken)} break(s) of the layering rules: " + "; ".join(broken))
    return "\n".join([
        BEGIN,
        "",
        f"{len(graph)} modules in {len(ug)} units, {n_edges} import arrows between units ({rules}).",
        "An arrow `a --> b`: a module of `a` imports one of `b` (function-local imports included). The "
        f"{n_hidden} arrows to {' and '.join(f'`{u}`' for u in UBIQUITOUS)} (constants, `XenError`), which any "
        "unit may import, are left out.",
        "",
        "```mermaid",
        mermaid(ug),
        "```",
        "",
        END,
    ])


def render(text: str, graph: dict[str, set[str]] | None = None) -> str:
    """``text`` (the markdown page) with its generated section replaced."""
    if BEGIN not in text or END not in text:
        raise SystemExit(f"{DOC}: the markers {BEGIN!r} and {END!r} are missing")
    head, _, rest = text.partition(BEGIN)
    _, _, tail = rest.partition(END)
    return head + section(graph) + tail


def main(argv: Iterable[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--check", action="store_true",
                    help="exit 1 when docs/architecture.md is stale or a layering rule breaks (writes nothing)")
    ap.add_argument("--doc", default=str(DOC), help="the markdown page (default: docs/architecture.md)")
    args = ap.parse_args(None if argv is None else list(argv))
    doc = Path(args.doc)
    text = doc.read_text()
    graph = module_graph()
    new = render(text, graph)
    if args.check:
        bad = violations(graph)
        for line in bad:
            print(f"architecture: {line}", file=sys.stderr)
        if new != text:
            print(f"architecture: {doc} is stale; run python scripts/architecture.py", file=sys.stderr)
        return 1 if bad or new != text else 0
    if new != text:
        doc.write_text(new)
        print(f"wrote {doc}")
    else:
        print(f"{doc} is up to date")
    return 0


if __name__ == "__main__":
    sys.exit(main())
