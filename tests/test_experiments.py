"""The paper's experiments, headless (``cosim experiments``), and what they show.

Measured on this repository's Cases (see the README's table):
- Case 1: the energy spent falls monotonically as gamma grows (the paper's Fig. 4).
- Case 3 (3 UAVs): the MPC's accumulated objective (7) is above both baselines'.
- The MPC's margin over the better baseline is larger with 3 UAVs than with 2.
Not reproduced, and therefore not asserted (reported in the README and on the issue):
in Case 2 Voronoi tracking scores above the MPC, and in both Cases Voronoi keeps its
worst vehicle in view slightly longer; the MPC, looking 3 s ahead, trades altitude
(camera footprint) for closeness, and at a climb rate of 0.5 m/s that cannot be
undone within its horizon when a group splits.
"""

from __future__ import annotations

import csv

import pytest

from cosim.app.experiments import CASE1_GAMMAS, run_experiments


@pytest.fixture(scope="module")
def experiments(tmp_path_factory):
    out = tmp_path_factory.mktemp("experiments")
    rows = run_experiments(out, jobs=2, quiet=True)
    return out, rows


def pick(rows, case, planner=None):
    return [r for r in rows if r["case"] == case and (planner is None or r["planner"] == planner)]


def test_outputs_are_complete(experiments):
    out, rows = experiments
    assert len(rows) == len(CASE1_GAMMAS) + 6
    with open(out / "results.csv", newline="") as f:
        table = list(csv.DictReader(f))
    assert len(table) == len(rows) and {r["case"] for r in table} == {"case1", "case2", "case3"}
    assert (out / "results.md").read_text().count("\n") == len(rows) + 2
    for name in ("case1_paths.png", "case1_terms.png", "case2_paths_objective.png", "case3_paths_objective.png"):
        assert (out / name).stat().st_size > 10_000
    for r in rows:  # every run kept the constraints
        assert r["min_separation"] >= 10.0 and r["min_clearance"] > 2.0


def test_case1_energy_falls_as_gamma_grows(experiments):
    """Fig. 4's trade-off: where energy has a price (gamma > 0) the flown energy falls as the
    price grows.  At gamma = 0 energy is free and the planner's choice among sequences of
    equal QoS decides it (with (3)/(4) decided to 1e-6 m, Case 1 at gamma = 0 flies 157.5
    against 187.5 at gamma = 0.001), so it is only compared with the highest price."""
    _, rows = experiments
    case1 = sorted(pick(rows, "case1"), key=lambda r: r["gamma"])
    energy = [r["energy"] for r in case1]
    assert [r["gamma"] for r in case1] == sorted(CASE1_GAMMAS)
    priced = [e for r, e in zip(case1, energy) if r["gamma"] > 0]
    assert all(a > b for a, b in zip(priced, priced[1:])), energy
    assert energy[0] > energy[-1], energy


def test_case3_mpc_beats_both_baselines(experiments):
    _, rows = experiments
    mpc = pick(rows, "case3", "mpc")[0]["objective"]
    assert mpc > pick(rows, "case3", "voronoi")[0]["objective"]
    assert mpc > pick(rows, "case3", "standoff")[0]["objective"]


def test_mpc_margin_grows_with_a_third_uav(experiments):
    _, rows = experiments

    def margin(case):
        best_baseline = max(pick(rows, case, "voronoi")[0]["objective"], pick(rows, case, "standoff")[0]["objective"])
        return pick(rows, case, "mpc")[0]["objective"] - best_baseline

    assert margin("case3") > margin("case2")
