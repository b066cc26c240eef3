"""cosim: co-simulation of multi-UAV video surveillance of road traffic on uneven terrain.

Implements Savkin & Huang, *Multi-UAV Navigation for Optimized Video Surveillance of
Ground Vehicles on Uneven Terrains*, with SUMO (libsumo) driving the vehicles.
"""

import importlib.metadata
import importlib.util
import os
from pathlib import Path

try:
    __version__ = importlib.metadata.version("cosim")  # one place: the package metadata (pyproject.toml)
except importlib.metadata.PackageNotFoundError:  # run from a checkout that is not installed
    __version__ = "0+unknown"


def _pin_proj_database() -> None:
    """Point PROJ at rasterio's bundled database before SUMO can point it at its own.

    ``import sumo`` / ``import libsumo`` set ``PROJ_DATA`` to SUMO's older PROJ
    database when it is unset, after which rasterio fails on CRSs it has not
    resolved yet.  Setting it first (only if the user did not) avoids that.
    netconvert, run as a subprocess, gets SUMO's own environment (see ``cosim.traffic.roads``).
    """
    if os.environ.get("PROJ_DATA") or os.environ.get("PROJ_LIB"):
        return
    spec = importlib.util.find_spec("rasterio")
    if spec is None or spec.origin is None:
        return
    proj_data = Path(spec.origin).parent / "proj_data"
    if proj_data.is_dir():
        os.environ["PROJ_DATA"] = str(proj_data)


_pin_proj_database()
