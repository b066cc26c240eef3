"""Terrain: bilinear heights, line of sight against dense sampling, DEM loading."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cosim.errors import InputError
from cosim.model.dem import generate_hills, load_dem, save_geotiff
from cosim.model.terrain import Terrain

from .references import min_clearance_reference


def random_terrain(rng, nx=12, ny=9, dx=3.0, dy=2.0, relief=20.0):
    return Terrain(rng.uniform(0, relief, (ny, nx)), x0=-5.0, y0=7.0, dx=dx, dy=dy)


def dense_min_clearance(terrain, a, b, samples=20001):
    """Plain reference: sample every segment far below the cell size."""
    t = np.linspace(0.0, 1.0, samples)
    p = a[:, None, :] + t[None, :, None] * (b - a)[:, None, :]
    ground = terrain.height(p[..., 0], p[..., 1])
    return (p[..., 2] - ground).min(axis=1)


def test_height_interpolates_nodes_and_is_bilinear():
    rng = np.random.default_rng(1)
    terr = random_terrain(rng)
    xs, ys = terr.grid_xy()
    X, Y = np.meshgrid(xs, ys)
    assert np.allclose(terr.height(X, Y), terr.heights)
    # centre of a cell is the mean of its four corners
    cx, cy = xs[3] + terr.dx / 2, ys[4] + terr.dy / 2
    expected = terr.heights[4:6, 3:5].mean()
    assert terr.height(cx, cy) == pytest.approx(expected)
    assert np.isnan(terr.height(xs[0] - 1.0, ys[0]))


def test_max_slope_bounds_sampled_gradient():
    rng = np.random.default_rng(2)
    terr = random_terrain(rng)
    xmin, ymin, xmax, ymax = terr.bounds
    x = rng.uniform(xmin, xmax - 0.01, 5000)
    y = rng.uniform(ymin, ymax - 0.01, 5000)
    e = 1e-4
    gx = (terr.height(x + e, y) - terr.height(x, y)) / e
    gy = (terr.height(x, y + e) - terr.height(x, y)) / e
    assert np.hypot(gx, gy).max() <= terr.max_slope + 1e-3


@pytest.mark.parametrize("seed", range(6))
def test_min_clearance_matches_dense_sampling(seed):
    rng = np.random.default_rng(seed)
    terr = random_terrain(rng)
    xmin, ymin, xmax, ymax = terr.bounds
    m = 300
    a = np.column_stack([rng.uniform(xmin, xmax, m), rng.uniform(ymin, ymax, m), rng.uniform(0, 30, m)])
    b = np.column_stack([rng.uniform(xmin, xmax, m), rng.uniform(ymin, ymax, m), rng.uniform(0, 30, m)])
    # include axis-parallel, diagonal-through-nodes and zero-length segments
    b[:10, 1] = a[:10, 1]
    b[10:20, 0] = a[10:20, 0]
    b[20:25] = a[20:25]
    exact = terr.min_clearance(a, b)
    dense = dense_min_clearance(terr, a, b)
    # the exact minimum is never above a sampled one, and sampling at step dt misses
    # at most slope_bound * segment_length * dt below it
    length = np.linalg.norm(b - a, axis=1)
    lipschitz = (terr.max_slope + 1) * length
    assert np.all(exact <= dense + 1e-9)
    assert np.all(dense - exact <= lipschitz / 20000 + 1e-9)


def test_grazing_segments_agree_with_dense_sampling():
    """Segments that just touch a ridge: classification agrees beyond the tolerance."""
    rng = np.random.default_rng(7)
    terr = random_terrain(rng, relief=10.0)
    xmin, ymin, xmax, ymax = terr.bounds
    m = 200
    a = np.column_stack([rng.uniform(xmin, xmax, m), rng.uniform(ymin, ymax, m), np.zeros(m)])
    b = np.column_stack([rng.uniform(xmin, xmax, m), rng.uniform(ymin, ymax, m), np.zeros(m)])
    exact = terr.min_clearance(a, b)
    # lift each segment so that it grazes the surface: min clearance becomes +-2 cm
    lift = -exact + rng.choice([-0.02, 0.02], m)
    a[:, 2] += lift
    b[:, 2] += lift
    los = terr.line_of_sight(a, b)
    dense = dense_min_clearance(terr, a, b, samples=50001)
    length = np.linalg.norm(b - a, axis=1)
    resolvable = np.abs(dense) > (terr.max_slope + 1) * length / 50000 + 1e-6
    assert resolvable.sum() > m * 0.8
    assert np.array_equal(los[resolvable], (dense >= 0)[resolvable])
    assert np.array_equal(los, lift > -exact)


def test_target_on_surface_is_visible_from_straight_above():
    rng = np.random.default_rng(3)
    terr = random_terrain(rng)
    x, y = 10.0, 12.0
    ground = float(terr.height(x, y))
    a = np.array([[x, y, ground + 20.0]])
    b = np.array([[x, y, ground]])
    assert terr.line_of_sight(a, b)[0]


def test_hill_blocks_sight_line():
    xs = np.arange(0, 101, 1.0)
    X, Y = np.meshgrid(xs, xs)
    h = 40 * np.exp(-((X - 50) ** 2 + (Y - 50) ** 2) / (2 * 8.0 ** 2))
    terr = Terrain(h, 0.0, 0.0, 1.0, 1.0)
    blocked = terr.line_of_sight([[20, 50, 25]], [[80, 50, 0]])
    clear = terr.line_of_sight([[20, 10, 25]], [[80, 10, 0]])
    assert not blocked[0] and clear[0]


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10_000), n=st.integers(2, 6))
def test_line_of_sight_property_dense(seed, n):
    rng = np.random.default_rng(seed)
    terr = Terrain(rng.normal(0, 5, (n, n + 1)), 0.0, 0.0, 1.5, 2.5)
    xmin, ymin, xmax, ymax = terr.bounds
    a = np.column_stack([rng.uniform(xmin, xmax, 50), rng.uniform(ymin, ymax, 50), rng.normal(0, 8, 50)])
    b = np.column_stack([rng.uniform(xmin, xmax, 50), rng.uniform(ymin, ymax, 50), rng.normal(0, 8, 50)])
    exact = terr.min_clearance(a, b)
    dense = dense_min_clearance(terr, a, b, samples=4001)
    length = np.linalg.norm(b - a, axis=1)
    assert np.all(exact <= dense + 1e-9)
    assert np.all(dense - exact <= (terr.max_slope + 1) * length / 4000 + 1e-9)


def test_geotiff_round_trip(tmp_path):
    terr = generate_hills(seed=4, bounds=(100.0, 200.0, 180.0, 260.0), cell=2.0, n_hills=5)
    path = tmp_path / "t.tif"
    save_geotiff(terr, path)
    back = load_dem(path)
    assert back.shape == terr.shape
    assert (back.x0, back.y0, back.dx, back.dy) == (terr.x0, terr.y0, terr.dx, terr.dy)
    assert np.allclose(back.heights, terr.heights, atol=1e-4)


def test_esri_ascii_grid_and_hgt_load(tmp_path):
    import rasterio
    from affine import Affine

    data = np.arange(12, dtype=np.float32).reshape(3, 4)  # north-up rows
    asc = tmp_path / "t.asc"
    with rasterio.open(asc, "w", driver="AAIGrid", height=3, width=4, count=1, dtype="float32",
                       transform=Affine(5.0, 0.0, 10.0, 0.0, -5.0, 40.0)) as ds:
        ds.write(data, 1)
    terr = load_dem(asc)
    assert terr.shape == (3, 4) and terr.dx == terr.dy == 5.0
    assert (terr.x0, terr.y0) == (12.5, 27.5)
    assert terr.heights[0, 0] == data[-1, 0]  # row 0 is the south edge
    # SRTM .hgt: 1201x1201 big-endian int16 named by its SW corner, geographic
    hgt = tmp_path / "N36W085.hgt"
    (np.arange(1201 * 1201) % 700).astype(">i2").tofile(hgt)
    srtm = load_dem(hgt)
    assert srtm.shape == (1201, 1201)
    assert srtm.dy == pytest.approx(92.66, rel=1e-3)  # 3 arc-seconds of latitude
    assert srtm.dx == pytest.approx(92.66 * np.cos(np.radians(36.5)), rel=1e-3)


def test_load_dem_errors(tmp_path):
    with pytest.raises(InputError, match="does not exist"):
        load_dem(tmp_path / "missing.tif")
    bad = tmp_path / "bad.tif"
    bad.write_text("not a raster")
    with pytest.raises(InputError, match="not a readable raster"):
        load_dem(bad)


def test_generated_hills_are_seeded_and_tall():
    b = (0.0, 0.0, 200.0, 200.0)
    t1 = generate_hills(seed=5, bounds=b)
    t2 = generate_hills(seed=5, bounds=b)
    t3 = generate_hills(seed=6, bounds=b)
    assert np.array_equal(t1.heights, t2.heights)
    assert not np.array_equal(t1.heights, t3.heights)
    assert t1.heights.max() > 30.0  # taller than Zmax: must be flown around
    valley = [[(0.0, 100.0), (200.0, 100.0)]]
    tv = generate_hills(seed=5, bounds=b, valleys=valley)
    ground = generate_hills(seed=5, bounds=b, n_hills=0)
    along = (np.linspace(0, 200, 50), np.full(50, 100.0))
    assert np.allclose(tv.height(*along), ground.height(*along))  # no hill on the valley floor
    assert tv.heights.max() > 30.0


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10**6))
def test_compiled_line_of_sight_equals_the_numpy_reference(seed):
    rng = np.random.default_rng(seed)
    terr = Terrain(rng.normal(0, 6, (rng.integers(2, 30), rng.integers(2, 30))), -3.0, 2.0, 1.7, 2.3)
    xmin, ymin, xmax, ymax = terr.bounds
    m = 200
    lo, hi = np.array([xmin - 2, ymin - 2, -10]), np.array([xmax + 2, ymax + 2, 15])
    a, b = rng.uniform(lo, hi, (m, 3)), rng.uniform(lo, hi, (m, 3))
    b[:20, 0] = a[:20, 0]  # axis-parallel segments
    b[20:30] = a[20:30]    # zero-length ones
    fast, ref = terr.min_clearance(a, b), min_clearance_reference(terr, a, b)
    assert np.array_equal(np.isinf(fast), np.isinf(ref))
    assert np.allclose(fast[np.isfinite(ref)], ref[np.isfinite(ref)], rtol=0, atol=1e-9)
