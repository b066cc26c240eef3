"""Convert matplotlib's Jacksboro fault DEM sample (``jacksboro_fault_dem.npz``) to a GeoTIFF.

Usage (from the repository root):  python terrain/convert_jacksboro.py

The sample ships with matplotlib (``mpl-data/sample_data``): 344 x 403 int16
elevations [m] at 3 arc-seconds, north-up (row 0 is the northern edge), with the
raster's outer edges in degrees (``xmin``/``xmax`` longitudes; ``ymin`` is the
*northern* latitude in the file, ``ymax`` the southern).  Output:
``terrain/jacksboro.tif``, EPSG:4326, lossless deflate, int16.
"""

from pathlib import Path

import cosim  # noqa: F401  (pins PROJ to rasterio's database)
import matplotlib.cbook
import numpy as np
import rasterio
from affine import Affine

OUT = Path(__file__).resolve().parent / "jacksboro.tif"


def main() -> None:
    with np.load(matplotlib.cbook.get_sample_data("jacksboro_fault_dem.npz", asfileobj=False)) as d:
        elevation = d["elevation"]
        west, east = float(d["xmin"]), float(d["xmax"])
        north, south = max(float(d["ymin"]), float(d["ymax"])), min(float(d["ymin"]), float(d["ymax"]))
        dx, dy = float(d["dx"]), float(d["dy"])
    ny, nx = elevation.shape
    assert abs((east - west) - nx * dx) < 1e-9 and abs((north - south) - ny * dy) < 1e-9
    transform = Affine(dx, 0.0, west, 0.0, -dy, north)
    with rasterio.open(OUT, "w", driver="GTiff", width=nx, height=ny, count=1, dtype="int16",
                       crs="EPSG:4326", transform=transform, compress="deflate") as ds:
        ds.write(elevation.astype(np.int16), 1)
        ds.update_tags(SOURCE="matplotlib sample_data jacksboro_fault_dem.npz (USGS)", UNITS="metre")
    print(f"wrote {OUT} ({ny} x {nx}, {elevation.min()}..{elevation.max()} m)")


if __name__ == "__main__":
    main()
