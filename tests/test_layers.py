"""The package's layers: each imports only the layers before it, no module cycle, no libsumo below sim.

    errors <- model <- traffic <- planners <- config <- sim <- observers <- app <- api <- envs <- cli

Every ``import`` and ``from ... import`` of every module is read from its source
(the ones inside functions included), resolved to the ``cosim`` module it names,
and checked against that order; the module graph must have no cycle.
"""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "cosim"
LAYERS = ("errors", "model", "traffic", "planners", "config", "sim", "observers", "app", "api", "envs", "cli")


def module_name(path: Path, root: Path = PACKAGE) -> str:
    parts = list(path.relative_to(root.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imports_of(path: Path, root: Path = PACKAGE) -> list[tuple[int, str]]:
    """(line, module) of every cosim module ``path`` imports."""
    name = module_name(path, root)
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            found += [(node.lineno, a.name) for a in node.names if a.name.split(".")[0] == root.name]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[:len(base) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if target.split(".")[0] != root.name:
                continue
            found.append((node.lineno, target))
            for alias in node.names:  # "from . import roads": the submodule itself
                if (root.parent / (target + "." + alias.name).replace(".", "/")).with_suffix(".py").is_file() or \
                        (root.parent / (target + "." + alias.name).replace(".", "/") / "__init__.py").is_file():
                    found.append((node.lineno, f"{target}.{alias.name}"))
    return found


def layer_of(module: str) -> int | None:
    """Index of a module's layer (None for the package itself: ``cosim/__init__.py``)."""
    parts = module.split(".")
    return LAYERS.index(parts[1]) if len(parts) > 1 else None


def import_graph(root: Path = PACKAGE) -> dict[str, list[tuple[int, str]]]:
    modules = {module_name(p, root): p for p in sorted(root.rglob("*.py"))}
    graph = {}
    for name, path in modules.items():
        graph[name] = [(line, target) for line, target in imports_of(path, root) if target in modules]
    return graph


def upward_imports(graph) -> list[str]:
    bad = []
    for name, targets in graph.items():
        here = layer_of(name)
        for line, target in targets:
            there = layer_of(target)
            if here is None or there is None:
                if here is None and there is not None and target != name:
                    bad.append(f"{name}:{line} imports {target} (the package root imports no layer)")
                continue
            if there > here:
                bad.append(f"{name}:{line} imports {target}: {LAYERS[there]} comes after {LAYERS[here]}")
    return bad


def cycles(graph) -> list[list[str]]:
    """Strongly connected components with more than one module (or a self-import)."""
    index, low, stack, on, out, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for _, w in graph.get(v, ()):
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
            if len(comp) > 1 or any(w == v for _, w in graph.get(v, ())):
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_every_module_sits_in_a_layer():
    for path in PACKAGE.rglob("*.py"):
        name = module_name(path)
        assert name == "cosim" or name.split(".")[1] in LAYERS, f"{path} is in no layer"


def test_no_import_goes_up_a_layer():
    assert upward_imports(import_graph()) == []


def test_no_import_cycle():
    assert cycles(import_graph()) == []


#: the MPC package's own layers, in order (``cosim/planners/mpc/__init__.py``)
MPC_LAYERS = ("tuning", "bundles", "hypotheses", "qos_table", "constraints", "bounds", "tree", "search",
              "best_response", "exact", "bounded")


def mpc_upward_imports(graph) -> list[str]:
    """Imports inside ``cosim.planners.mpc`` from a later layer of ``MPC_LAYERS``."""
    bad = []
    for name, targets in graph.items():
        if not name.startswith("cosim.planners.mpc."):
            continue
        here = MPC_LAYERS.index(name.split(".")[3])
        for line, target in targets:
            if target.startswith("cosim.planners.mpc.") and MPC_LAYERS.index(target.split(".")[3]) > here:
                bad.append(f"{name}:{line} imports {target}")
    return bad


def test_the_mpc_package_is_a_stack_of_its_layers():
    modules = {n for n in import_graph() if n.startswith("cosim.planners.mpc.")}
    assert all(n.split(".")[3] in MPC_LAYERS for n in modules)
    assert mpc_upward_imports(import_graph()) == []


def test_the_checks_catch_an_upward_import_and_a_cycle(tmp_path):
    """The same checks on a copy of the package with one import added from model to sim,
    and with a planner module importing the planner registry that imports it."""
    import shutil

    copy = tmp_path / "cosim"
    shutil.copytree(PACKAGE, copy, ignore=shutil.ignore_patterns("__pycache__"))
    uav = copy / "model" / "uav.py"
    uav.write_text(uav.read_text() + "\nfrom ..sim.records import SampleRecord  # noqa\n")
    voronoi = copy / "planners" / "tracking" / "voronoi.py"
    voronoi.write_text(voronoi.read_text() + "\nfrom ..registry import PLANNERS  # noqa\n")
    bounds = copy / "planners" / "mpc" / "bounds" / "terminal.py"
    bounds.write_text(bounds.read_text() + "\nfrom ..exact import MpcPlanner  # noqa\n")
    graph = import_graph(copy)
    assert any("cosim.planners.mpc.bounds.terminal" in b for b in mpc_upward_imports(graph))
    assert any("cosim.model.uav" in b and "sim comes after model" in b for b in upward_imports(graph))
    assert any({"cosim.planners.registry", "cosim.planners.tracking.voronoi"} <= set(c) for c in cycles(graph))


@pytest.mark.parametrize("module", ["cosim.planners", "cosim.planners.mpc", "cosim.model", "cosim.model.uav",
                                    "cosim.config", "cosim.config.scenario", "cosim.config.sweep", "cosim.cli"])
def test_importing_does_not_load_libsumo(module):
    code = f"import sys, {module}; assert 'libsumo' not in sys.modules, 'libsumo loaded'"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr


def test_cosim_help_does_not_load_libsumo_or_rerun():
    code = ("import sys\nfrom cosim.cli import main\ntry:\n    main(['--help'])\nexcept SystemExit:\n    pass\n"
            "assert 'libsumo' not in sys.modules and 'rerun' not in sys.modules, 'heavy module loaded'")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "run" in done.stdout and "sweep" in done.stdout
