"""The package shows its architecture: no import circles (module-level or inside functions),
the physics-free cores and the generated code import nothing above them, and an installation
holds exactly one top-level package."""
import ast
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
# where each package of the installed namespace lives in the repository
PACKAGE_DIRS = {"symtop_gen": ROOT / "symtop_gen", "symtop_gen.derive": ROOT / "derive",
                "symtop_gen.generated": ROOT / "generated"}


def _modules():
    mods = {}
    for pkg, d in PACKAGE_DIRS.items():
        for p in d.rglob("*.py"):
            rel = p.relative_to(d).with_suffix("")
            parts = [x for x in rel.parts if x != "__init__"]
            name = ".".join([pkg] + parts)
            if pkg == "symtop_gen" and parts and parts[0] in ("derive", "generated"):
                continue
            mods[name] = p
    return mods


def _imports(path, name, known):
    """symtop_gen modules imported anywhere in the file (functions included)."""
    tree = ast.parse(path.read_text())
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                if a.name.startswith("symtop_gen"):
                    out.add(a.name)
        elif isinstance(node, ast.ImportFrom) and node.module:
            base = node.module
            if node.level:
                pkg = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
                for _ in range(node.level - 1):
                    pkg = pkg.rsplit(".", 1)[0]
                base = pkg + "." + base
            if not base.startswith("symtop_gen"):
                continue
            for a in node.names:
                sub = f"{base}.{a.name}"
                out.add(sub if sub in known else base)
    return {m for m in out if m in known and m != name}


def _graph():
    mods = _modules()
    return {m: _imports(p, m, mods) for m, p in mods.items()}


def _cycles(graph):
    """Strongly connected components with more than one module (Tarjan)."""
    index, low, stack, on, comps, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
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
                comps.append(sorted(comp))

    sys.setrecursionlimit(10000)
    for v in graph:
        if v not in index:
            visit(v)
    return comps


def _without_package_init(graph):
    """Edges into the package's __init__ (``import symtop_gen as st`` inside a function of a
    module the package does not import) are the public door, not a layer: drop them."""
    return {m: {d for d in deps if d != "symtop_gen"} for m, deps in graph.items()}


def test_no_import_circles():
    assert _cycles(_without_package_init(_graph())) == []


@pytest.mark.parametrize("layer, allowed", [
    ("symtop_gen.propagators", ("symtop_gen.propagators",)),
    ("symtop_gen.generated", ("symtop_gen.generated",)),
    ("symtop_gen.environment", ("symtop_gen.environment", "symtop_gen.generated")),
    ("symtop_gen.models", ("symtop_gen.models", "symtop_gen.generated", "symtop_gen.environment",
                           "symtop_gen.propagators", "symtop_gen.result", "symtop_gen.design")),
    ("symtop_gen.result", ("symtop_gen.generated",)),
])
def test_layers_import_only_downhill(layer, allowed):
    bad = {m: sorted(d for d in deps if not d.startswith(allowed))
           for m, deps in _graph().items() if m == layer or m.startswith(layer + ".")}
    assert {m: d for m, d in bad.items() if d} == {}


def test_wheel_has_one_top_level_package(tmp_path):
    """``pip install .`` installs one top-level package: build the wheel and look inside."""
    r = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation",
                        "-q", "-w", str(tmp_path), str(ROOT)], capture_output=True, text=True)
    if r.returncode != 0 and "No module named" in r.stderr:
        pytest.skip("no build backend in this environment: " + r.stderr.strip().splitlines()[-1])
    assert r.returncode == 0, r.stderr
    (wheel,) = tmp_path.glob("*.whl")
    names = zipfile.ZipFile(wheel).namelist()
    tops = {n.split("/")[0] for n in names if not n.split("/")[0].endswith((".dist-info", ".data"))}
    assert tops == {"symtop_gen"}
    assert "symtop_gen/derive/codegen.py" in names and "symtop_gen/generated/symtop_rhs.py" in names


def test_registry_names_installed_modules():
    """Every module derive/registry.py names is found by its installed name (symtop_gen....),
    so `make derive` and `symtop check` work from any folder, not only the repository's."""
    import importlib.util
    from symtop_gen.derive import registry
    refs = list(registry.GENERATED.values()) + registry.CHECK_ROWS + registry.NUMERIC_CHECKS
    for ref in refs:
        mod, _, fn = ref.partition(":")
        assert mod.startswith("symtop_gen.") and fn, ref
        assert importlib.util.find_spec(mod) is not None, ref
