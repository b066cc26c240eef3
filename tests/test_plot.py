"""``cosim plot``: bad run directories and output paths as one line, exit 2, nothing written;
flat ground without a height scale; the targets' paths, seen and unseen, in the legend."""

from __future__ import annotations

import dataclasses
import shutil

import pytest

from cosim.app.run import execute, prepare

from .conftest import HILLS, NETWORKS, run_cli


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """A hills run (relief) and a flat-ground run (urban with its DEM replaced by flat ground)."""
    root = tmp_path_factory.mktemp("plot")
    scenario, terrain = prepare(HILLS)
    execute(dataclasses.replace(scenario, duration=8.0), terrain, root / "hills")
    from cosim.model.terrain import Terrain

    scenario, terrain = prepare(NETWORKS / "urban" / "scenario.toml", planner="nearest")
    flat = Terrain(terrain.heights * 0.0, terrain.x0, terrain.y0, terrain.dx, terrain.dy)
    from cosim.model.dem import save_geotiff

    dem = root / "flat.tif"
    save_geotiff(flat, dem)
    execute(dataclasses.replace(scenario, duration=8.0, terrain_path=dem), flat, root / "flat")
    return root


def test_the_picture_has_the_targets_paths_and_a_height_scale_only_with_relief(runs, capsys):
    for name, relief in (("hills", True), ("flat", False)):
        out = runs / f"{name}.svg"
        assert run_cli("plot", str(runs / name), "--out", str(out)) == 0
        svg = out.read_text()
        assert "target path, seen" in svg and "target path, unseen" in svg
        assert ("terrain height [m]" in svg) == relief, name
        assert ("flat ground" in svg) == (not relief)


def test_bad_run_directories_and_outputs_are_one_line_exit_2_nothing_written(runs, tmp_path, capsys):
    no_uavs = tmp_path / "no_uavs"
    shutil.copytree(runs / "hills", no_uavs)
    (no_uavs / "uavs.csv").unlink()
    corrupt = tmp_path / "corrupt"
    shutil.copytree(runs / "hills", corrupt)
    (corrupt / "run.json").write_text('{"files": ')
    cases = [
        ([str(tmp_path / "nothing"), "--out", str(tmp_path / "p.png")], "is not a run directory (no such folder)"),
        ([str(no_uavs), "--out", str(tmp_path / "p.png")], "has no uavs.csv"),
        ([str(corrupt), "--out", str(tmp_path / "p.png")], "run.json: is not valid JSON"),
        ([str(runs / "hills"), "--out", str(tmp_path / "p.xyz")], "--out: unknown image format '.xyz'"),
        ([str(runs / "hills"), "--out", str(tmp_path / "missing" / "p.png")], "--out: its folder"),
        ([str(runs / "hills"), "--out", str(tmp_path)], "--out: unknown image format"),
        ([str(runs / "hills"), "--out", "/proc/cosim-plot.png"], "--out: cannot be written"),  # even for root
    ]
    for args, message in cases:
        assert run_cli("plot", *args) == 2, args
        err = capsys.readouterr().err.strip()
        assert len(err.splitlines()) == 1 and message in err and "Traceback" not in err, err
    assert not (tmp_path / "p.png").exists() and not (tmp_path / "missing").exists()
