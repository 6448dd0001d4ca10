"""The registry is the only list of experts and score columns.

Every string constant of the package code (``xen_core``, ``xen_ros``; docstrings aside) that equals a score
column of :data:`xen_core.experts.REGISTRY` must stand in a module that belongs to the entry producing that
column: the package of its scorer (``xen_core/experts/scene/`` for ``ffp``) or its CLI hook module
(``ExpertSpec.cli``). Anywhere else, a column name is a hand-written copy of the registry.
"""
from __future__ import annotations

import ast
from pathlib import Path

from xen_core.experts import REGISTRY, ExpertSpec

REPO = Path(__file__).resolve().parents[2]

#: (module prefix, column): the few places that may name another entry's column, and why.
ALLOWED = {
    # FOL-Ensemble is built from an AnoPred and a FOL checkpoint: it names its two parts.
    ("xen_core.baselines.fol_ensemble", "anopred"),
    ("xen_core.baselines.fol_ensemble", "fol"),
    # the synthetic score generator draws each fused column from its own distribution (test data).
    ("xen_core.examples", "ffp"), ("xen_core.examples", "str"), ("xen_core.examples", "int"),
    ("xen_core.examples", "beh"),
}


def _owners(spec: ExpertSpec) -> tuple[str, ...]:
    """Modules that belong to ``spec``: its scorer's package and its CLI hook module."""
    package = spec.scorer.partition(":")[0].rpartition(".")[0]
    return tuple(m for m in (package, spec.cli) if m)


def _module(path: Path) -> str:
    rel = path.relative_to(REPO).with_suffix("")
    parts = rel.parts[:-1] if rel.name == "__init__" else rel.parts
    return ".".join(parts)


def _inside(module: str, prefix: str) -> bool:
    return module == prefix or module.startswith(prefix + ".")


def _docstrings(tree: ast.AST) -> set[int]:
    out = set()
    for node in ast.walk(tree):
        body = getattr(node, "body", None)
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)) and body \
                and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
            out.add(id(body[0].value))
    return out


def column_constants(path: Path) -> list[tuple[int, str]]:
    """``(line, column)`` of every non-docstring string constant of ``path`` that is a registry column."""
    columns = {c for s in REGISTRY.values() for c in s.columns}
    tree = ast.parse(path.read_text(), str(path))
    docs = _docstrings(tree)
    return [(n.lineno, n.value) for n in ast.walk(tree)
            if isinstance(n, ast.Constant) and isinstance(n.value, str) and n.value in columns and id(n) not in docs]


def stray_columns() -> list[str]:
    owner = {c: _owners(s) for s in REGISTRY.values() for c in s.columns}
    out = []
    for root in ("xen_core", "xen_ros"):
        for path in sorted((REPO / root).rglob("*.py")):
            module = _module(path)
            if module == "xen_core.experts":
                continue  # the registry itself
            for line, col in column_constants(path):
                if any(_inside(module, m) for m in owner[col]):
                    continue
                if any(_inside(module, m) and c == col for m, c in ALLOWED):
                    continue
                out.append(f"{path.relative_to(REPO)}:{line}: {col!r}")
    return out


def test_score_columns_are_listed_only_in_the_registry():
    stray = stray_columns()
    assert not stray, "score columns written by hand outside the registry (read xen_core.experts instead):\n" \
        + "\n".join(stray)


def test_the_check_finds_a_hand_written_list(tmp_path):
    """The scan sees a tuple of columns, a dict key and a subscript, and skips docstrings."""
    p = tmp_path / "m.py"
    p.write_text('"""ffp and str."""\nA = ("ffp", "str")\nB = {"int": 1}\ndef f(m):\n    """beh"""\n'
                 '    return m["beh"]\n')
    assert column_constants(p) == [(2, "ffp"), (2, "str"), (3, "int"), (6, "beh")]


def test_every_column_has_its_support_and_colour():
    """What the callers read per column: the calibrated ones have a KDE support, every one a plot colour."""
    from xen_core.experts import CALIBRATED_COLUMNS, DEFAULT_SUPPORT, colours

    assert list(DEFAULT_SUPPORT) == list(CALIBRATED_COLUMNS)
    assert set(colours()) == {c for s in REGISTRY.values() for c in s.columns}
