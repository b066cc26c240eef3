"""Who sees whom: the camera cone (5) and the terrain line of sight.

Vehicle j at ground point P = (x, y, z) is seen from UAV i at (x_i, y_i, z_i) iff
  (5)  sqrt((x_i - x)^2 + (y_i - y)^2) <= (z_i - z) tan(alpha / 2), and
  the segment from the UAV to P is not occluded by the terrain.
For the sight line, P is lifted onto the DEM surface where the draped road lies
a few centimetres below it (road shapes are linear between DEM samples, the
surface is bilinear), so a vehicle is never hidden by its own road.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .terrain import Terrain


@dataclass(frozen=True, eq=False)
class Sight:
    """Pairwise sight between observers (rows) and targets (columns).

    in_cone: (5) holds; clear: the line of sight is not occluded (only computed,
    and only meaningful, where in_cone; False elsewhere); distance: 3D distance [m].
    """

    in_cone: np.ndarray
    clear: np.ndarray
    distance: np.ndarray

    @property
    def seen(self) -> np.ndarray:
        return self.in_cone & self.clear


def in_cone(observers: np.ndarray, targets: np.ndarray, cone_angle: float) -> np.ndarray:
    """(5) for every observer (..., 3) against every target (M, 3): shape (..., M)."""
    o = np.asarray(observers, dtype=float)[..., None, :]
    t = np.asarray(targets, dtype=float)
    horizontal = np.hypot(o[..., 0] - t[:, 0], o[..., 1] - t[:, 1])
    return horizontal <= (o[..., 2] - t[:, 2]) * np.tan(cone_angle / 2)


def lift_to_surface(targets: np.ndarray, terrain: Terrain) -> np.ndarray:
    """Targets (M, 3) with z raised to the DEM surface where they lie below it (the end
    points of their sight lines); unchanged outside the DEM."""
    ground = terrain.height(targets[:, 0], targets[:, 1])
    lifted = targets.copy()
    lifted[:, 2] = np.maximum(targets[:, 2], np.where(np.isnan(ground), targets[:, 2], ground))
    return lifted


def sight(observers: np.ndarray, targets: np.ndarray, terrain: Terrain, cone_angle: float) -> Sight:
    """Cone, line of sight and distance for every (observer, target) pair.

    observers: (K, 3) [m]; targets: (M, 3) [m].  Line of sight is evaluated only for
    pairs inside the cone.
    """
    o = np.asarray(observers, dtype=float).reshape(-1, 3)
    t = np.asarray(targets, dtype=float).reshape(-1, 3)
    cone = in_cone(o, t, cone_angle)
    distance = np.linalg.norm(o[:, None, :] - t[None, :, :], axis=-1)
    clear = np.zeros_like(cone)
    if cone.any():
        lifted = lift_to_surface(t, terrain)
        i, j = np.nonzero(cone)
        clear[i, j] = terrain.line_of_sight(o[i], lifted[j])
    return Sight(cone, clear, distance)
