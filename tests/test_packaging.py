"""The installable package: its version from the metadata, the example scenarios copied out,
the default scenario found outside the repository.  The wheel itself (built, installed alone
into a fresh environment, run from an empty folder) is checked by ``.ci/wheel`` after the suite."""

from __future__ import annotations

import dataclasses
import importlib.metadata

import pytest

import cosim
from cosim.app.run import execute, prepare
from cosim.config.scenario import default_scenario, examples_root

from .conftest import ROOT, run_cli


def test_the_version_comes_from_the_package_metadata(capsys):
    with pytest.raises(SystemExit) as done:
        run_cli("--version")
    assert done.value.code == 0
    printed = capsys.readouterr().out.strip()
    assert printed == f"cosim {importlib.metadata.version('cosim')}" == f"cosim {cosim.__version__}"


def test_examples_are_copied_out_runnable_and_not_overwritten_unasked(tmp_path, capsys, monkeypatch):
    out = tmp_path / "ex"
    assert run_cli("examples", str(out)) == 0
    assert "cosim run" in capsys.readouterr().out
    committed = sorted(p.name for p in (ROOT / "networks").iterdir() if p.is_dir() and any(p.glob("*.toml")))
    assert sorted(p.name for p in out.iterdir()) == sorted(committed + ["terrain"])
    assert (out / "hills" / "scenario.toml").read_text().count('terrain = "../terrain/hills.tif"') == 1
    monkeypatch.chdir(tmp_path)
    scenario, terrain = prepare(out / "hills" / "scenario.toml")  # its DEM found through the rewritten path
    assert scenario.terrain_path == (out / "terrain" / "hills.tif").resolve()
    outcome, _ = execute(dataclasses.replace(scenario, duration=2.0), terrain, None)
    assert outcome.status == "finished"
    for name in ("case1", "berlin", "jacksboro"):
        prepare(out / name / "scenario.toml")  # every example loads with its DEM, from the copy
    (out / "hills" / "scenario.toml").write_text("edited")
    assert run_cli("examples", str(out)) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "exists and is not empty (use --overwrite" in err
    assert (out / "hills" / "scenario.toml").read_text() == "edited"
    assert run_cli("examples", str(out), "--overwrite") == 0
    assert (out / "hills" / "scenario.toml").read_text() != "edited"
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".ex.")]
    assert run_cli("examples", str(tmp_path / "no" / "such" / "dir")) == 2
    assert "does not exist" in capsys.readouterr().err


def test_the_default_scenario_is_found_outside_the_repository(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # no ./networks here
    assert examples_root() is not None
    assert default_scenario() == examples_root() / "networks" / "hills" / "scenario.toml"
    assert default_scenario().is_file()
