"""Terrain that hides vehicles: the ablation planner's model, the occlusion metrics against the
trace, and the committed scenarios where the terrain occludes."""

from __future__ import annotations

import dataclasses
import json
from collections import defaultdict

import numpy as np

from cosim.app.run import execute, prepare
from cosim.planners import make_planner
from cosim.planners.mpc.hypotheses import Targets, node_qos

from .conftest import NETWORKS, read_csv
from .helpers import wall_terrain


def test_the_ablation_model_counts_an_occluded_target_as_seen():
    terrain = wall_terrain()
    uav = np.array([[14.0, 20.0, 25.0], [30.0, 20.0, 25.0]])  # the first behind the wall, the second far away
    target = np.array([[[5.0, 20.0, 0.0]]])                      # in the first UAV's cone, behind the wall
    sample = Targets(target, np.ones(1), np.zeros(1, dtype=np.intp)).sample(0, terrain)
    with_los = node_qos(uav, sample, terrain, np.pi / 2, 0.1)
    cone_only = node_qos(uav, sample, terrain, np.pi / 2, 0.1, line_of_sight=False)
    assert with_los[0, 0] == -0.1                     # occluded: unseen
    assert cone_only[0, 0] == 1.0 / np.linalg.norm(uav[0] - target[0, 0])
    assert with_los[1, 0] == cone_only[1, 0] == -0.1  # out of the cone either way


def test_the_compiled_standing_qos_sees_the_wall_as_the_plain_one_does():
    """``grow.standing_qos`` (hovering nodes' QoS, raising the MPC's floor) on the wall: the
    UAV behind it does not see the target with the line of sight, and does without."""
    from cosim.model.terrain import LOS_TOLERANCE
    from cosim.planners.mpc.bundles import Sight, grid_of
    from cosim.planners.mpc.bundles import plain as kernel_args
    from cosim.planners.mpc.tree.grow import standing_qos

    terrain = wall_terrain()
    uav = np.array([[14.0, 20.0, 25.0], [30.0, 20.0, 25.0]])
    target = np.array([[[5.0, 20.0, 0.0]]])
    sample = Targets(target, np.ones(1), np.zeros(1, dtype=np.intp)).sample(0, terrain)
    ends = np.column_stack([uav, np.zeros(2)])
    for los in (True, False):
        sight = Sight(target, target.copy(), float(np.tan(np.pi / 4)), los, LOS_TOLERANCE, np.zeros(1))
        fast = standing_qos(*kernel_args(ends, 0, sight, 0.1, grid_of(terrain)))
        plain = node_qos(uav, sample, terrain, np.pi / 2, 0.1, line_of_sight=los)
        assert np.array_equal(fast[:, 0, :], plain)
    assert fast[0, 0, 0] > 0 and plain[0, 0] > 0  # without the line of sight: seen through the wall



def test_the_compiled_standing_qos_decides_one_points_heights_as_the_plain_one_does():
    """``grow.standing_qos`` traces, of the rows at one horizontal point, only the sight lines
    between the lowest clear and the highest blocked height found so far: with heights on
    both sides of where the target behind the wall comes into sight, in shuffled order and
    mixed with rows at other points, every value is the plain model's."""
    from cosim.model.terrain import LOS_TOLERANCE
    from cosim.planners.mpc.bundles import Sight, grid_of
    from cosim.planners.mpc.bundles import plain as kernel_args
    from cosim.planners.mpc.tree.grow import standing_qos

    terrain = wall_terrain(8.0)
    target = np.array([[[5.0, 20.0, 0.0]], [[4.0, 21.0, 0.0]]])  # two samples
    heights = np.linspace(12.0, 30.0, 37)
    points = [(14.0, 20.0), (13.0, 20.0), (16.0, 19.5), (-0.0, 20.0), (0.0, 20.0)]
    uav = np.array([(x, y, z) for x, y in points for z in heights])
    uav = uav[np.random.default_rng(7).permutation(len(uav))]
    ends = np.column_stack([uav, np.zeros(len(uav))])
    sight = Sight(target, target.copy(), float(np.tan(np.pi / 4)), True, LOS_TOLERANCE, np.zeros(2))
    fast = standing_qos(*kernel_args(ends, 0, sight, 0.1, grid_of(terrain)))
    for g in range(2):
        sample = Targets(target[g:g + 1], np.ones(1), np.zeros(1, dtype=np.intp)).sample(0, terrain)
        plain = node_qos(uav, sample, terrain, np.pi / 2, 0.1)
        assert np.array_equal(fast[:, g, :], plain)
        cone = node_qos(uav, sample, terrain, np.pi / 2, 0.1, line_of_sight=False)
        at = uav[:, 0] == 14.0  # one point: hidden below some height, seen above it
        assert (plain[at, 0] > 0).any() and ((plain[at, 0] < 0) & (cone[at, 0] > 0)).any()

def test_the_ablation_planner_is_the_mpc_with_the_cone_only():
    scenario, terrain = prepare(NETWORKS / "canyon" / "scenario.toml", planner="mpc-nolos")
    planner = make_planner(scenario.problem, terrain)
    assert planner.name == "mpc-nolos" and planner.problem.line_of_sight is False
    assert make_planner(scenario.with_planner("mpc").problem, terrain).problem.line_of_sight is True


def test_occlusion_metrics_agree_with_the_trace(tmp_path):
    """occluded_share and longest_unseen recomputed from visibility.csv and vehicles.csv."""
    scenario, terrain = prepare(NETWORKS / "urban" / "wide.toml", planner="voronoi")
    scenario = dataclasses.replace(scenario, duration=20.0)
    execute(scenario, terrain, tmp_path / "run")
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    vis = read_csv(tmp_path / "run" / "visibility.csv")
    in_cone = [r for r in vis if r["in_cone"] == "1"]
    occluded = [r for r in in_cone if r["los_clear"] == "0"]
    assert len(occluded) > 0
    assert summary["occluded_share"] == len(occluded) / len(in_cone)
    runs, longest = defaultdict(int), 0
    for r in read_csv(tmp_path / "run" / "vehicles.csv"):
        runs[r["vehicle"]] = 0 if r["observed"] == "1" else runs[r["vehicle"]] + 1
        longest = max(longest, runs[r["vehicle"]])
    assert summary["longest_unseen"] == round(longest * scenario.step_length, 9)
