"""The package's layers, drawn from its imports: no circle, no arrow back up, the library apart from research.

Every ``import`` of the package's own modules counts, at any depth (an import inside a function that dodges a
circle at run time is still a circle). Importing a module also imports each package above it that the importer
is not inside (its ``__init__`` runs).
"""

import ast
import subprocess
import sys
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "lgc_jax"

# Bottom to top: a module may import its own layer (without a circle) or one below, never one above.
LAYERS = (
    ("maths and plumbing", ("so3", "model", "checkpoint", "runtime", "programs", "distributed", "resample", "trajectory", "plots", "schema")),
    ("dynamics and data", ("integrate", "data")),
    ("objectives", ("losses", "metrics")),
    ("configs and runs", ("config", "runs")),
    ("estimation and streaming", ("bias", "stream", "identity")),
    ("processes", ("train", "evaluate", "pretrained", "ensemble", "baselines")),
    ("face", ("cli",)),
    ("research", ("research",)),
)


def module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {module_name(p): p for p in PACKAGE.rglob("*.py")}


def imported(name: str, path: Path) -> set[str]:
    """The package's modules that ``name`` (the module at ``path``) imports, with the packages that run."""
    is_package = path.name == "__init__.py"
    targets = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            targets |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = name.split(".")[: len(name.split(".")) - node.level + is_package]
                base = ".".join(anchor + ([base] if base else []))
            submodules = {f"{base}.{a.name}" for a in node.names} & set(MODULES)
            targets |= submodules or {base}
    deps = set()
    for target in targets:
        while target and target not in MODULES:
            target = target.rpartition(".")[0]
        while target and target != "lgc_jax":
            if target != name and not name.startswith(target + "."):
                deps.add(target)
            target = target.rpartition(".")[0]
    return deps


GRAPH = {name: imported(name, path) for name, path in MODULES.items()}


def layer_of(name: str) -> int:
    top = name.split(".")[1]
    return next(i for i, (_, members) in enumerate(LAYERS) if top in members)


def test_every_module_has_a_layer_and_says_what_it_owns():
    for name, path in MODULES.items():
        if name != "lgc_jax":
            layer_of(name)  # StopIteration: a module no layer names
        doc = ast.get_docstring(ast.parse(path.read_text()))
        assert doc and doc.splitlines()[0].strip(), f"{path}: no first docstring line saying what it owns"


def test_no_import_runs_back_up_a_layer():
    upward = [(a, b) for a, deps in GRAPH.items() if a != "lgc_jax" for b in deps if layer_of(b) > layer_of(a)]
    assert not upward, f"imports that run up a layer: {upward}"


def test_the_imports_draw_no_circle():
    # Tarjan's strongly connected components; any of more than one module is a circle.
    index, low, stack, on_stack, circles = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in GRAPH[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while not component or component[-1] != v:
                component.append(stack.pop())
                on_stack.discard(component[-1])
            if len(component) > 1:
                circles.append(sorted(component))

    for v in GRAPH:
        if v not in index:
            visit(v)
    assert not circles, f"import circles: {circles}"


def test_the_graph_sees_imports_inside_functions():
    """The check above can fail: research modules import each other inside functions, and it sees them."""
    assert "lgc_jax.research.tuning" in GRAPH["lgc_jax.research.reproduce"]


EXTRAS = ("matplotlib", "rosbags", "h5py", "imufusion", "ahrs", "vqf", "torch")  # pyproject's optional extras


def test_the_library_imports_with_the_research_package_and_the_extras_absent():
    """Every module outside ``lgc_jax.research`` but ``lgc_jax.plots`` (the ``plots`` extra's) imports, and the
    command-line tool parses, in a process where importing ``lgc_jax.research`` or any extra's package fails: the
    README's main job runs after ``pip install -e .`` (until session 20 ``lgc_jax.train`` needed matplotlib)."""
    core = sorted(n for n in MODULES if not n.startswith("lgc_jax.research") and n != "lgc_jax.plots")
    script = f"""
import importlib, importlib.abc, sys
class Absent(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name == "lgc_jax.research" or name.startswith("lgc_jax.research.") or name.split(".")[0] in {EXTRAS!r}:
            raise ImportError(name + " is absent in this test")
sys.meta_path.insert(0, Absent())
for name in {core!r}:
    importlib.import_module(name)
from lgc_jax import cli
for command in ("correct", "train", "download"):
    try:
        cli.main([command, "--help"])
    except SystemExit as e:
        assert e.code == 0, (command, e.code)
print("imported", len({core!r}))
"""
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120, check=False)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert f"imported {len(core)}" in proc.stdout
