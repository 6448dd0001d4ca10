"""The layering rules of the code (an AST scan of every module) and the picture of docs/architecture.md.

Rules (``scripts/architecture.py``): no ``xen_core`` module imports ``xen_ros``; ``xen_core.scores`` imports only
``inputs``, ``errors``, ``config`` (where the constants are); no import cycle between the top-level
subpackages.
"""
from __future__ import annotations

import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SCRIPT = REPO / "scripts" / "architecture.py"


@pytest.fixture(scope="module")
def arch():
    spec = importlib.util.spec_from_file_location("xen_architecture", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def graph(arch):
    return arch.module_graph()


def test_scan_sees_every_module(arch, graph):
    n = sum(1 for _ in (REPO / "xen_core").rglob("*.py")) + sum(1 for _ in (REPO / "xen_ros").rglob("*.py"))
    assert len(graph) == n
    # a known module-level and a known function-local import are both seen
    assert "xen_core.scores.lowpass" in graph["xen_core.scores.calibration"]
    assert "xen_core.experts.offline" in graph["xen_ros.nodes.expert_node"]


def test_imports_of_resolves_relative_local_and_skips_type_checking(arch, tmp_path):
    pkg = tmp_path / "xen_core" / "sub"
    pkg.mkdir(parents=True)
    (pkg / "__init__.py").write_text("from . import a\n")
    src = pkg / "b.py"
    src.write_text("from typing import TYPE_CHECKING\nfrom .a import f\nfrom .. import errors\n"
                   "if TYPE_CHECKING:\n    from xen_ros import nodes\n"
                   "def g():\n    import xen_ros.tools.bag\n    from numpy import array\n")
    got = arch.imports_of("xen_core.sub.b", src)
    assert {"xen_core.sub.a", "xen_core.sub.a.f", "xen_core", "xen_core.errors", "xen_ros.tools.bag"} <= got
    assert "xen_ros" not in got and not any(m.startswith("numpy") for m in got)
    assert arch.imports_of("xen_core.sub", pkg / "__init__.py") == {"xen_core.sub", "xen_core.sub.a"}


def test_rules_catch_each_kind_of_break(arch):
    bad = {
        "xen_core.cli.calibrate": {"xen_ros.tools.bag"},
        "xen_core.scores.recalibrate": {"xen_core.experts.offline", "xen_core.inputs.video", "xen_core.errors"},
        "xen_core.eval.evaluate": {"xen_core.scores.io"},
        "xen_core.scores.io": {"xen_core.config"},
        "xen_core.scores.lowpass": {"xen_core"},
        "xen_ros.tools.bag": {"xen_core.cli.info"},
        "xen_core.experts.offline": {"xen_core.scores.io"},
    }
    v = arch.violations(bad)
    assert "xen_core.cli.calibrate imports xen_ros.tools.bag (xen_core must not import xen_ros)" in v
    assert [x for x in v if x.startswith("xen_core.scores.recalibrate imports xen_core.experts.offline")]
    assert not [x for x in v if "inputs.video" in x or "imports xen_core.errors" in x or "scores.io imports" in x]
    assert [x for x in v if x.startswith("xen_core.scores.lowpass imports xen_core ")]  # the root: not allowed
    assert [x for x in v if x.startswith("import cycle") and "xen_core.experts" in x and "xen_core.scores" in x]
    assert [x for x in v if x.startswith("import cycle") and "xen_core.cli" in x and "xen_ros.tools" in x]
    assert arch.cycles({"a": {"b"}, "b": {"c"}, "c": set()}) == []
    assert arch.cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]


def test_xen_core_never_imports_xen_ros(graph):
    bad = sorted(f"{m} -> {d}" for m, deps in graph.items() if m.startswith("xen_core") for d in deps
                 if d.startswith("xen_ros"))
    assert not bad, bad


def test_scores_imports_only_inputs_errors_config(arch, graph):
    allowed = ("xen_core.scores", *arch.SCORES_ALLOWED)
    bad = sorted(f"{m} -> {d}" for m, deps in graph.items() if arch.unit(m) == "xen_core.scores" for d in deps
                 if arch.unit(d) not in allowed)
    assert not bad, bad


def test_no_import_cycle_between_subpackages(arch, graph):
    assert arch.cycles(arch.unit_graph(graph)) == []


def test_architecture_picture_is_current(arch, graph):
    """docs/architecture.md holds what scripts/architecture.py makes of the code now."""
    text = arch.DOC.read_text()
    assert arch.render(text, graph) == text, "docs/architecture.md is stale: run python scripts/architecture.py"
    r = subprocess.run([sys.executable, str(SCRIPT), "--check"], capture_output=True, text=True, cwd=REPO)
    assert r.returncode == 0, r.stderr


def test_stale_picture_is_detected(arch, graph):
    text = arch.DOC.read_text()
    stale = arch.render(text, {**graph, "xen_core.madeup": {"xen_core.errors"}})
    assert stale != text
    assert arch.render(stale, graph) == text
