"""Rules that hold across the package and the tests (read from the sources, like ``test_layers``).

- Test modules import shared code from ``tests/helpers.py`` (and the reference and network
  builders), never from one another.
- The MPC's search settings live in ``MpcTuning``: no test rebinds a module-level constant.
- Code and docstrings carry no dates: measurements and history go to ``docs/dev/``.
"""

from __future__ import annotations

import ast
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
        'def test_a(monkeypatch):\n    monkeypatch.setattr("cosim.planners.mpc.tree.TIERED_FROM", 0)\n'
        'def test_b(monkeypatch, m):\n    monkeypatch.setattr(m, "PAIR_SEARCH_FROM", 0.0)\n'
        'def test_c(monkeypatch, m):\n    monkeypatch.setattr(m, "pair_search", None)\n')
    assert len(rebound_constants(tmp_path)) == 2


DATE = re.compile(r"20[0-9][0-9]-[0-9][0-9]-[0-9][0-9]")


def test_the_package_carries_no_dates():
    found = [f"{p.relative_to(ROOT)}:{i}" for p in sorted(PACKAGE.rglob("*.py"))
             for i, line in enumerate(p.read_text().splitlines(), 1) if DATE.search(line)]
    assert found == []
