"""Rules that hold across the package and the tests (read from the sources, like ``test_layers``).

- Test modules import shared code from ``tests/helpers.py`` (and the reference and network
  builders), never from one another.
- The MPC's search settings live in ``MpcTuning``: no test rebinds a module-level constant.
- Code and docstrings carry no dates: measurements and history go to ``docs/dev/``.
- Docstrings name only modules (and names in them) that exist.
"""

from __future__ import annotations

import ast
import keyword
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
TESTS = ROOT / "tests"
PACKAGE = ROOT / "cosim"


def test_no_test_module_imports_another(root: Path = TESTS) -> None:
    bad = []
    for path in sorted(root.glob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom) and node.module and node.module.split(".")[-1].startswith("test_"):
                bad.append(f"{path.name}:{node.lineno} imports {node.module}")
    assert bad == []


def rebound_constants(root: Path = TESTS) -> list[str]:
    """``monkeypatch.setattr(..., "NAME", ...)`` or ``setattr("module.NAME", ...)`` calls whose
    NAME is an upper-case module constant."""
    bad = []
    for path in sorted(root.glob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            if not (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
                    and node.func.attr == "setattr" and node.args):
                continue
            names = [a.value for a in node.args[:2] if isinstance(a, ast.Constant) and isinstance(a.value, str)]
            for name in names:
                last = name.rsplit(".", 1)[-1]
                if re.fullmatch(r"[A-Z][A-Z0-9_]+", last):
                    bad.append(f"{path.name}:{node.lineno} rebinds {name}")
    return bad


def test_no_test_rebinds_a_module_constant():
    assert rebound_constants() == []


def test_the_constant_check_catches_a_rebinding(tmp_path):
    (tmp_path / "test_x.py").write_text(
        'def test_a(monkeypatch):\n    monkeypatch.setattr("cosim.planners.mpc.tree.builder.TIERED_FROM", 0)\n'
        'def test_b(monkeypatch, m):\n    monkeypatch.setattr(m, "PAIR_SEARCH_FROM", 0.0)\n'
        'def test_c(monkeypatch, m):\n    monkeypatch.setattr(m, "pair_search", None)\n')
    assert len(rebound_constants(tmp_path)) == 2


DATE = re.compile(r"20[0-9][0-9]-[0-9][0-9]-[0-9][0-9]")


def test_the_package_carries_no_dates():
    found = [f"{p.relative_to(ROOT)}:{i}" for p in sorted(PACKAGE.rglob("*.py"))
             for i, line in enumerate(p.read_text().splitlines(), 1) if DATE.search(line)]
    assert found == []


EXT = {"toml", "rrd", "md", "csv", "py", "json", "tif", "png", "xml", "sumocfg"}
EXTERNAL = {"dask", "numpy", "np", "numba", "scipy", "rerun", "rr", "libsumo", "sumolib", "rasterio", "pyproj",
            "pytest", "matplotlib", "traci", "osmium", "math"}
#: scenario sections: ``planner.levels`` is a key, not a module
SECTIONS = {"uav", "planner", "objective", "run", "targets", "expect", "information", "sumo", "terrain"}
REF = re.compile(r"``([a-z_][a-z0-9_]*(?:\.[A-Za-z_][A-Za-z0-9_]*)*)(?:\([^`]*\))?``")


def _top_names(path: Path) -> set[str]:
    """Names a module defines or imports at its top level."""
    names = set()
    for n in ast.parse(path.read_text()).body:
        if isinstance(n, (ast.FunctionDef, ast.ClassDef)):
            names.add(n.name)
        elif isinstance(n, (ast.Assign, ast.AnnAssign)):
            for tg in (n.targets if isinstance(n, ast.Assign) else [n.target]):
                names |= {x.id for x in ast.walk(tg) if isinstance(x, ast.Name)}
        elif isinstance(n, (ast.Import, ast.ImportFrom)):
            names |= {(a.asname or a.name).split(".")[0] for a in n.names}
    return names


def stale_references(package: Path = PACKAGE) -> list[str]:
    """Double-backticked references in the package's docstrings (``module``, ``module.name``,
    ``cosim.x.y``) that name a module which does not exist, or a name its module lacks.  A
    reference's first part is looked up as a module beside or above the docstring's own, or
    any module of that name; names local to the docstring (the module's own, a function's
    arguments), scenario sections, files and outside packages are not references."""
    root = package.parent
    mods = {}
    for p in package.rglob("*.py"):
        parts = list(p.relative_to(root).with_suffix("").parts)
        mods[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = p
    tops = {m: _top_names(p) for m, p in mods.items()}
    idents = set()
    for p in mods.values():
        for n in ast.walk(ast.parse(p.read_text())):
            if isinstance(n, ast.Name):
                idents.add(n.id)
            elif isinstance(n, ast.Attribute):
                idents.add(n.attr)
            elif isinstance(n, ast.arg):
                idents.add(n.arg)
            elif isinstance(n, (ast.FunctionDef, ast.ClassDef)):
                idents.add(n.name)
            elif isinstance(n, ast.keyword) and n.arg:
                idents.add(n.arg)
            elif isinstance(n, ast.Constant) and isinstance(n.value, str) and n.value.isidentifier():
                idents.add(n.value)  # a column, a key
    last: dict[str, list[str]] = {}
    for m in mods:
        last.setdefault(m.rsplit(".", 1)[-1], []).append(m)

    def modules_named(first: str, here: str) -> list[str]:
        pkg = here.split(".") if mods[here].name == "__init__.py" else here.split(".")[:-1]
        near = [".".join(pkg[:k] + [first]) for k in range(len(pkg), 0, -1) if ".".join(pkg[:k] + [first]) in mods]
        return sorted(set(near[:1]) | set(last.get(first, [])))

    def has(module: str, name: str) -> bool:
        return name in tops[module] or f"{module}.{name}" in mods

    bad = []
    for m, p in sorted(mods.items()):
        tree = ast.parse(p.read_text())
        for node in [tree] + [n for n in ast.walk(tree) if isinstance(n, (ast.FunctionDef, ast.ClassDef))]:
            doc = ast.get_docstring(node, clean=False) or ""
            local = tops[m] | {"self"}
            if isinstance(node, ast.FunctionDef):
                local |= {a.arg for a in node.args.args + node.args.kwonlyargs}
            for ref in REF.findall(doc):
                first, *rest = ref.split(".")
                if (rest and rest[-1] in EXT) or first in EXTERNAL or keyword.iskeyword(first):
                    continue
                if first == "cosim":
                    full = ref
                    while full not in mods and "." in full:
                        full = full.rsplit(".", 1)[0]
                    tail = ref[len(full) + 1:].split(".")[0] if ref != full else ""
                    if full not in mods or (tail and not has(full, tail)):
                        bad.append(f"{m}: ``{ref}``")
                    continue
                found = modules_named(first, m)
                if first in SECTIONS and first not in local and not (rest and any(has(x, rest[0]) for x in found)):
                    continue
                if found:
                    if rest and not any(has(x, rest[0]) for x in found) and first not in local:
                        bad.append(f"{m}: ``{ref}``: {found[0]} has no {rest[0]}")
                elif first not in local and first not in idents:
                    bad.append(f"{m}: ``{ref}``: names no module")
    return bad


def test_docstrings_name_only_modules_and_names_that_exist():
    assert stale_references() == []


def test_the_reference_check_catches_a_removed_module(tmp_path):
    """A copy of the package without ``mpc/search/in_parts.py`` (named by ``exact``'s
    docstring) and with a docstring naming a module that never was."""
    import shutil

    copy = tmp_path / "cosim"
    shutil.copytree(PACKAGE, copy, ignore=shutil.ignore_patterns("__pycache__"))
    (copy / "planners" / "mpc" / "search" / "in_parts.py").unlink()
    run = copy / "app" / "run.py"
    run.write_text(run.read_text().replace('"""Runs:', '"""Runs (``rundir.prepare``):', 1))
    bad = stale_references(copy)
    assert any("in_parts" in b for b in bad) and any("rundir" in b for b in bad)


PATH_REF = re.compile(r"`((?:cosim|tests|benchmarks|networks|sweeps|terrain|docs)/[\w./-]*)`")
DOTTED_REF = re.compile(r"`(cosim(?:\.[a-z_][a-z0-9_]*)+)")
LINK = re.compile(r"\]\(([^)#:\s]+)\)")


def stale_paths(root: Path = ROOT) -> list[str]:
    """Repository paths (`cosim/...`, `docs/...`), dotted modules (`cosim.x.y`) and relative
    links in the README and the docs (not the design log, which is history) that do not exist."""
    modules = {".".join(p.relative_to(root).with_suffix("").parts).removesuffix(".__init__")
               for p in (root / "cosim").rglob("*.py")}
    bad = []
    for doc in [root / "README.md", *sorted((root / "docs").rglob("*.md"))]:
        if doc.name == "exact-planner-log.md":
            continue
        text = doc.read_text()
        for ref in PATH_REF.findall(text):
            if not any(c in ref for c in "*<>") and not (root / ref.rstrip("/.")).exists():
                bad.append(f"{doc.relative_to(root)}: `{ref}`")
        for ref in DOTTED_REF.findall(text):
            if not any(ref == m or ref.startswith(m + ".") for m in modules):
                bad.append(f"{doc.relative_to(root)}: `{ref}`")
        for ref in LINK.findall(text):
            if not (doc.parent / ref).exists():
                bad.append(f"{doc.relative_to(root)}: ({ref})")
    return bad


def test_the_readme_and_the_docs_name_only_files_and_modules_that_exist():
    assert stale_paths() == []


def test_the_path_check_catches_a_removed_module(tmp_path):
    (tmp_path / "cosim" / "app").mkdir(parents=True)
    (tmp_path / "cosim" / "app" / "run.py").write_text("")
    (tmp_path / "docs").mkdir()
    (tmp_path / "README.md").write_text("See `cosim/app/batch.py`, `cosim.app.run` and [the guide](docs/guide.md).\n")
    assert stale_paths(tmp_path) == ["README.md: `cosim/app/batch.py`", "README.md: (docs/guide.md)"]
