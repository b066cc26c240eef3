"""Draping networks over DEMs: lane z against the DEM, for generated and existing networks."""

from __future__ import annotations

import numpy as np
import pytest

from cosim.errors import InputError
from cosim.model.dem import load_dem
from cosim.traffic import roads

from . import tiny_networks
from .conftest import NETWORKS, ROOT, tilted_plane
from .helpers import TOLERANCE


@pytest.mark.parametrize("name", sorted(TOLERANCE))
def test_committed_lane_shapes_lie_on_the_dem(name):
    terrain = load_dem(ROOT / "terrain" / f"{name}.tif")
    shapes = roads.lane_shapes(NETWORKS / name / f"{name}.net.xml")
    assert len(shapes) > 50 and any(len(s) > 20 for s in shapes)
    err = np.concatenate([s[:, 2] - terrain.height(s[:, 0], s[:, 1]) for s in shapes])
    assert np.all(np.isfinite(err))
    assert np.abs(err).max() <= TOLERANCE[name]
    z = np.concatenate([s[:, 2] for s in shapes])
    assert z.max() - z.min() > 1.0  # the roads are really 3D


def test_drape_network_built_in_code_on_a_tilted_plane(tmp_path):
    """A T junction written as plain XML, built flat, then draped: z follows the plane."""
    nodes = [("W", 0, 100), ("C", 100, 100), ("E", 200, 100), ("S", 100, 0)]
    edges = [("WC", "W", "C"), ("CW", "C", "W"), ("CE", "C", "E"), ("EC", "E", "C"), ("SC", "S", "C"),
             ("CS", "C", "S")]
    flat = tiny_networks.build(tmp_path, "flat", nodes, edges)
    plane = tilted_plane()
    draped = tmp_path / "draped.net.xml"
    roads.drape_network(flat, plane, draped, max_spacing=5.0)
    shapes = roads.lane_shapes(draped)
    err = np.concatenate([s[:, 2] - plane.height(s[:, 0], s[:, 1]) for s in shapes])
    # flat junctions of radius <= 8 m on a slope of |grad| = 0.054
    assert np.abs(err).max() <= 0.054 * 8
    # the edge line itself carries the DEM heights exactly
    assert roads.network_boundary(draped) == pytest.approx((0.0, 0.0, 200.0, 100.0), abs=0.01)


def test_redrape_existing_network_onto_another_dem(tmp_path):
    """Any existing .net.xml (here the committed hills network) re-draped onto a new DEM."""
    plane = tilted_plane(gx=-0.03, gy=0.04, base=50.0)
    out = tmp_path / "hills_on_plane.net.xml"
    roads.drape_network(NETWORKS / "hills" / "hills.net.xml", plane, out)
    shapes = roads.lane_shapes(out)
    err = np.concatenate([s[:, 2] - plane.height(s[:, 0], s[:, 1]) for s in shapes])
    assert np.abs(err).max() <= 0.05 * 8
    assert len(shapes) == len(roads.lane_shapes(NETWORKS / "hills" / "hills.net.xml"))


def test_drape_refuses_a_dem_that_does_not_cover_the_network(tmp_path):
    small = tilted_plane(bounds=(0.0, 0.0, 100.0, 100.0))
    with pytest.raises(InputError, match="outside the DEM"):
        roads.drape_network(NETWORKS / "hills" / "hills.net.xml", small, tmp_path / "x.net.xml")


def test_sumo_tool_failure_is_reported(tmp_path):
    with pytest.raises(roads.SumoToolError, match="netconvert failed"):
        roads.export_plain(tmp_path / "missing.net.xml", tmp_path / "p")
