#!/usr/bin/env python3
"""One-off (issue 19): rewrite uses of the old ``xen_ros.conversions`` module to ``xen_ros.messages.<family>``.

``python scripts/migrate_conversions.py . FILE...`` replaces ``from xen_ros import conversions as cv`` (module
or function level) by imports of the names the scope uses, from their family module, and strips the ``cv.``
prefix; ``from xen_ros.conversions import A, B`` likewise. For branches written against the old module; delete
this script once they are merged.
"""
import ast, re, sys
from pathlib import Path

ROOT = Path(sys.argv[1])
FAMS = ["common", "qos", "images", "boxes", "diagnostics", "calibration"]
WHERE = {}
for f in FAMS:
    t = ast.parse((ROOT / "xen_ros/messages" / f"{f}.py").read_text())
    for n in t.body:
        names = []
        if isinstance(n, (ast.FunctionDef, ast.ClassDef)):
            names = [n.name]
        elif isinstance(n, ast.Assign):
            for tg in n.targets:
                names += [e.id for e in (tg.elts if isinstance(tg, ast.Tuple) else [tg]) if isinstance(e, ast.Name)]
        for nm in names:
            WHERE.setdefault(nm, f)

def import_lines(names, indent):
    by = {}
    for n in sorted(names):
        by.setdefault(WHERE[n], []).append(n)
    out = []
    for f in sorted(by):
        line = f"{indent}from xen_ros.messages.{f} import {', '.join(sorted(by[f], key=str.lower))}"
        out.append(line)
    return out

def bound_names(scope):
    b = set()
    for n in ast.walk(scope):
        if isinstance(n, ast.Name) and isinstance(n.ctx, ast.Store): b.add(n.id)
        if isinstance(n, ast.arg): b.add(n.arg)
        if isinstance(n, (ast.FunctionDef, ast.ClassDef)) and n is not scope: b.add(n.name)
    return b

def process(path):
    text = path.read_text()
    tree = ast.parse(text)
    lines = text.split("\n")
    edits = []  # (lineno, col, end_lineno, end_col, replacement)
    line_repl = {}  # lineno -> list of lines
    parents = {}
    for p in ast.walk(tree):
        for c in ast.iter_child_nodes(p):
            parents[c] = p
    def scope_of(node):
        p = parents.get(node)
        while p is not None and not isinstance(p, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Module)):
            p = parents.get(p)
        return p
    warn = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module == "xen_ros" and any(a.name == "conversions" for a in node.names):
            assert len(node.names) == 1 and node.lineno == node.end_lineno, (path, node.lineno)
            alias = node.names[0].asname or "conversions"
            scope = scope_of(node)
            # local scopes with their own import are excluded from a module-level one
            inner = [s for s in ast.walk(scope) if isinstance(s, (ast.FunctionDef, ast.AsyncFunctionDef)) and s is not scope
                     and any(isinstance(i, ast.ImportFrom) and i.module == "xen_ros" and any(a.name == "conversions" for a in i.names)
                             for i in ast.walk(s))]
            skip = set()
            for s in inner:
                skip |= {id(x) for x in ast.walk(s)}
            used = set()
            for a in ast.walk(scope):
                if id(a) in skip:
                    continue
                if isinstance(a, ast.Attribute) and isinstance(a.value, ast.Name) and a.value.id == alias:
                    if a.attr not in WHERE:
                        warn.append(f"{path}:{a.lineno}: {alias}.{a.attr} unknown")
                        continue
                    used.add(a.attr)
                    edits.append((a.lineno, a.col_offset, a.end_lineno, a.end_col_offset, a.attr))
                elif isinstance(a, ast.Name) and a.id == alias and isinstance(a.ctx, ast.Load):
                    if not (isinstance(parents.get(a), ast.Attribute)):
                        warn.append(f"{path}:{a.lineno}: bare {alias} use")
            clash = used & bound_names(scope)
            if clash:
                warn.append(f"{path}:{node.lineno}: names clash with locals: {clash}")
            indent = re.match(r"\s*", lines[node.lineno - 1]).group(0)
            noqa = "  # noqa: E402" if "noqa: E402" in lines[node.lineno - 1] else ""
            line_repl[node.lineno] = [l + noqa for l in import_lines(used, indent)] if used else []
        elif isinstance(node, ast.ImportFrom) and node.module == "xen_ros.conversions":
            indent = re.match(r"\s*", lines[node.lineno - 1]).group(0)
            noqa = "  # noqa: E402" if "noqa: E402" in lines[node.lineno - 1] else ""
            names = [a.name for a in node.names]
            assert all(a.asname is None for a in node.names) and node.lineno == node.end_lineno
            line_repl[node.lineno] = [l + noqa for l in import_lines(names, indent)]
    # apply attribute edits right to left
    for (l, c, el, ec, rep) in sorted(edits, reverse=True):
        assert l == el
        s = lines[l - 1]
        lines[l - 1] = s[:c] + rep + s[ec:]
    out = []
    for i, l in enumerate(lines, 1):
        if i in line_repl:
            out += line_repl[i]
        else:
            out.append(l)
    new = "\n".join(out)
    if new != text:
        path.write_text(new)
        print("rewrote", path)
    for w in warn:
        print("WARN", w)

for p in sys.argv[2:]:
    process(Path(p))
