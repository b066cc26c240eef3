"""Georeference: a network in UTM with a net offset draped over DEMs in EPSG:4326 and in UTM
gets, at every node and shape point, the height of the DEM at the same place on Earth."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pytest

from cosim.errors import InputError
from cosim.model.dem import save_geotiff
from cosim.model.terrain import Terrain
from cosim.traffic import roads
from cosim.traffic.georef import dem_in_network_frame, read_location

from .conftest import NETWORKS
from .helpers import LAT0, LON0, OFFSET, dems, height, lonlat, utm_network


def test_a_network_point_gets_the_dem_height_at_the_same_place_on_earth(tmp_path):
    net = utm_network(tmp_path)
    assert read_location(net).offset == OFFSET and read_location(net).georeferenced
    geo, utm = dems(tmp_path, net)
    a = dem_in_network_frame(geo, net, cell=2.0)
    b = dem_in_network_frame(utm, net, cell=2.0)
    x, y = np.meshgrid(np.linspace(-20, 260, 57), np.linspace(-20, 260, 57))
    truth = height(*lonlat(x.ravel(), y.ravel()))
    # bilinear interpolation twice (the DEM's cells, then the 2 m grid): second derivatives of
    # the terrain are below 0.02 m/m^2 here, so each step errs by well under 0.05 m
    assert np.abs(a.height(x.ravel(), y.ravel()) - truth).max() < 0.05
    assert np.abs(b.height(x.ravel(), y.ravel()) - truth).max() < 0.05
    assert np.abs(a.heights - b.heights).max() < 0.08
    draped = tmp_path / "draped.net.xml"
    roads.drape_network(net, a, draped, max_spacing=2.0)
    root = ET.parse(draped).getroot()
    nodes = np.array([[float(j.get(k)) for k in ("x", "y", "z")] for j in root.iter("junction")
                      if j.get("type") != "internal"])
    assert len(nodes) == 9
    assert np.abs(nodes[:, 2] - height(*lonlat(nodes[:, 0], nodes[:, 1]))).max() < 0.05
    roads.export_plain(draped, tmp_path / "plain")
    points = np.array([[float(v) for v in p.split(",")] for e in ET.parse(tmp_path / "plain.edg.xml").getroot()
                       for p in e.get("shape", "").split()])
    assert len(points) > 100 and points.shape[1] == 3
    error = np.abs(points[:, 2] - height(*lonlat(points[:, 0], points[:, 1])))
    # within 10 m of a junction netconvert blends edge shapes into the junction's height
    # (SUMO's flat junctions, up to 0.3 m here); everywhere else the DEM's height
    near = np.hypot(points[:, None, 0] - nodes[None, :, 0], points[:, None, 1] - nodes[None, :, 1]).min(axis=1) <= 10
    assert (~near).sum() > 1000 and error[~near].max() < 0.01
    assert error[near].max() < 0.5


def test_a_dem_that_does_not_cover_the_network_names_both_extents(tmp_path):
    net = utm_network(tmp_path)
    small = tmp_path / "small.tif"
    save_geotiff(Terrain(np.zeros((10, 10)), LON0 + 0.5, LAT0, 0.0001, 0.0001), small, crs="EPSG:4326")
    with pytest.raises(InputError, match=r"small.tif: does not cover the network utm.net.xml: the DEM spans .* "
                                         r"and the network .* in EPSG:4326"):
        dem_in_network_frame(small, net)


def test_a_network_without_projection_needs_a_local_dem(tmp_path):
    geo, _ = dems(tmp_path, utm_network(tmp_path))
    with pytest.raises(InputError, match="has no projection"):
        dem_in_network_frame(geo, NETWORKS / "hills" / "hills.net.xml")
