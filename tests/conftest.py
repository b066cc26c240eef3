"""Shared fixtures: paths, a full run of the default scenario, tiny terrains."""

from __future__ import annotations

import csv
import os
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
NETWORKS = ROOT / "networks"
HILLS = NETWORKS / "hills" / "scenario.toml"
JACKSBORO = NETWORKS / "jacksboro" / "scenario.toml"


@pytest.fixture(autouse=True, scope="session")
def _rerun_home(tmp_path_factory):
    """Keep the rerun CLI's analytics out of the home directory."""
    home = tmp_path_factory.mktemp("xdg")
    os.environ["XDG_CONFIG_HOME"] = str(home / "config")
    os.environ["XDG_DATA_HOME"] = str(home / "data")


def read_csv(path: Path) -> list[dict[str, str]]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def run_cli(*args: str) -> int:
    from cosim.cli import main

    return main(list(args))


@pytest.fixture(scope="session")
def hills_run(tmp_path_factory) -> Path:
    """The default scenario run for its full duration (shared by the end-to-end checks)."""
    out = tmp_path_factory.mktemp("runs") / "hills"
    assert run_cli("run", str(HILLS), "--out", str(out), "--quiet") == 0
    return out


def tilted_plane(bounds=(-100.0, -100.0, 400.0, 400.0), cell=5.0, gx=0.05, gy=0.02, base=100.0):
    from cosim.model.terrain import Terrain

    xmin, ymin, xmax, ymax = bounds
    xs = np.arange(xmin, xmax + cell / 2, cell)
    ys = np.arange(ymin, ymax + cell / 2, cell)
    X, Y = np.meshgrid(xs, ys)
    return Terrain(base + gx * X + gy * Y, xmin, ymin, cell, cell)
