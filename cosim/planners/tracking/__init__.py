"""Tracking benchmarks: goals per UAV (Voronoi, standoff, nearest) steered by one
guidance law through one safety filter (``guidance``)."""

from .nearest import NearestPlanner
from .standoff import StandoffPlanner
from .voronoi import VoronoiPlanner

__all__ = ["NearestPlanner", "StandoffPlanner", "VoronoiPlanner"]
