"""Planner names: the built-in ones, plugins, and ``make_planner(problem, terrain)``.

``planner.name`` (and ``--planner``, the sweep axis ``planner``, ``[expect] beats``) is one of

- a built-in name (``BUILT_IN``: the paper's MPC, its line-of-sight ablation, the tracking
  benchmarks, the team planners);
- a name an installed package registers under the entry-point group ``cosim.planners``
  (``[project.entry-points."cosim.planners"] myplanner = "mypackage.module:MyPlanner"``);
- ``module:Class``: the class ``Class`` of the module ``module``, imported as Python imports it,
  with the working directory on the path (so a ``myplanner.py`` beside the scenario runs as
  ``myplanner:MyPlanner``, in Dask workers too).

A plugin class implements the ``Planner`` protocol (``planners.base``): built as
``Class(problem, terrain)``, ``plan(observation) -> PlanResult``.  Its plans are checked each
period (``CheckedPlanner``): an exception, a result that is not a ``PlanResult`` of the team's
size, an input beyond the limits or one that breaks (2), (3) or (4) over the period (checked
exactly as the safety filter checks) stops the run with ``PluginFailure``, one line naming the
plugin.  Built-in planners are trusted (their tests prove their plans feasible).
"""

from __future__ import annotations

import dataclasses
import importlib
import os
import re
import sys
from importlib.metadata import entry_points
from typing import Callable

import numpy as np

from ..model.terrain import Terrain
from ..model.uav import Control
from .base import Observation, Planner, PlanningProblem, PlanResult
from .mpc import BoundedPlanner, MpcPlanner
from .team import AssignPlanner, TeamPlanner
from .tracking import NearestPlanner, StandoffPlanner, VoronoiPlanner
from .tracking.guidance import SafetyFilter

#: The MPC's modes (``planner.mode``).
MPC_MODES = {"bounded": BoundedPlanner, "exact": MpcPlanner}
#: The entry-point group plugins register planners under.
ENTRY_POINT_GROUP = "cosim.planners"


def _mpc(problem: PlanningProblem, terrain: Terrain) -> Planner:
    """The paper's planner OS in an MPC loop (``planner.mode``: exact or bounded)."""
    return MPC_MODES[problem.planner.mode](problem, terrain)


def _mpc_nolos(problem: PlanningProblem, terrain: Terrain) -> Planner:
    """The ablation: the same MPC planning with the camera cone only (its model assumes every
    line of sight clear), to isolate what the terrain's line of sight is worth."""
    planner = MPC_MODES[problem.planner.mode](dataclasses.replace(problem, line_of_sight=False), terrain)
    planner.name = "mpc-nolos"
    return planner


#: Built-in planner factories by name, in the order the CLI and the docs list them.
REGISTRY = {"mpc": _mpc, "mpc-nolos": _mpc_nolos,
            **{p.name: p for p in (VoronoiPlanner, StandoffPlanner, NearestPlanner, AssignPlanner, TeamPlanner)}}
PLANNERS = BUILT_IN = tuple(REGISTRY)


class PlannerNotFound(ValueError):
    """A planner name that names no built-in planner, installed plugin or importable class."""


class PluginFailure(RuntimeError):
    """A plugin planner raised, or returned a plan the run cannot fly (one line, naming it)."""


def plugins() -> dict[str, str]:
    """The planners installed packages register (entry-point name -> ``module:Class``)."""
    return {ep.name: ep.value for ep in entry_points(group=ENTRY_POINT_GROUP)}


def _import_class(spec: str):
    module_name, _, attr = spec.partition(":")
    if not module_name or not attr:
        raise PlannerNotFound(f"planner {spec!r}: not a built-in name ({', '.join(BUILT_IN)}), an installed "
                              f"plugin ({', '.join(plugins()) or 'none installed'}) or module:Class")
    try:
        try:
            module = importlib.import_module(module_name)
        except ModuleNotFoundError as exc:
            here = os.getcwd()
            if exc.name != module_name.split(".")[0] or here in sys.path:
                raise
            sys.path.append(here)  # a module beside the scenario, as `python -m` would find it
            module = importlib.import_module(module_name)
    except ModuleNotFoundError as exc:
        if exc.name is not None and module_name.startswith(exc.name):  # the module itself is not there
            raise PlannerNotFound(f"planner {spec!r}: no module named {exc.name!r}") from None
        raise PlannerNotFound(f"planner {spec!r}: importing {module_name} raised ModuleNotFoundError: "
                              f"{' '.join(str(exc).split())}") from None
    except Exception as exc:  # the plugin's own import failed: say so in one line
        raise PlannerNotFound(f"planner {spec!r}: importing {module_name} raised {type(exc).__name__}: "
                              f"{' '.join(str(exc).split())}") from None
    obj = module
    for part in attr.split("."):
        if not hasattr(obj, part):
            raise PlannerNotFound(f"planner {spec!r}: module {module_name} has no {attr!r}")
        obj = getattr(obj, part)
    return obj


def resolve(name: str) -> Callable[[PlanningProblem, Terrain], Planner]:
    """The factory ``name`` names (module docstring), checked to look like a planner class or
    factory: callable, and a class with a ``plan`` method.  Raises ``PlannerNotFound``."""
    if name in REGISTRY:
        return REGISTRY[name]
    installed = plugins()
    spec = installed.get(name, name)
    if name in installed:
        try:
            found = next(ep for ep in entry_points(group=ENTRY_POINT_GROUP) if ep.name == name).load()
        except Exception as exc:
            raise PlannerNotFound(f"planner {name!r} (entry point {spec}): loading it raised "
                                  f"{type(exc).__name__}: {' '.join(str(exc).split())}") from None
    else:
        found = _import_class(spec)
    if not callable(found):
        raise PlannerNotFound(f"planner {name!r}: {spec} is not a class or a factory")
    if isinstance(found, type) and not callable(getattr(found, "plan", None)):
        raise PlannerNotFound(f"planner {name!r}: {spec} does not implement the Planner protocol "
                              "(no plan(observation) method)")
    return found


def describe(name: str) -> str:
    """One line saying what ``name`` is: the first sentence of its docstring (a class without
    one: of its module's), or why it cannot load."""
    try:
        found = resolve(name)
    except PlannerNotFound as exc:
        return f"cannot load: {exc}"
    doc = found.__doc__ or ""
    if not doc.strip() and isinstance(found, type):
        doc = sys.modules[found.__module__].__doc__ or ""
    paragraph = " ".join(doc.strip().split("\n\n")[0].split())
    end = re.search(r"\.\s+(?=[A-Z])", paragraph)  # a sentence ends where the next begins
    return (paragraph[:end.start() + 1] if end else paragraph) or "(no docstring)"


class CheckedPlanner:
    """A plugin planner whose every plan is checked before it is flown (module docstring)."""

    def __init__(self, inner: Planner, label: str, problem: PlanningProblem, terrain: Terrain) -> None:
        self.inner, self.label, self.problem = inner, label, problem
        self.name = str(getattr(inner, "name", label) or label)
        self.filter = SafetyFilter(problem, terrain, continuous=True)

    def plan(self, observation: Observation) -> PlanResult:
        t = observation.time
        try:
            result = self.inner.plan(observation)
        except Exception as exc:
            raise PluginFailure(f"planner {self.label!r} raised at t={t:.2f} s: {type(exc).__name__}: "
                                f"{' '.join(str(exc).split())}") from exc
        K = len(observation.uavs.x)
        if not isinstance(result, PlanResult):
            raise PluginFailure(f"planner {self.label!r} returned a {type(result).__name__} at t={t:.2f} s, "
                                "not a PlanResult")
        try:
            first = result.first
            first = Control(*(np.asarray(a, dtype=float).reshape(K) for a in (first.v, first.omega, first.u)))
        except (ValueError, TypeError, IndexError, AttributeError):
            raise PluginFailure(f"planner {self.label!r} returned a plan whose first input is not one per UAV "
                                f"({K}) at t={t:.2f} s") from None
        self._check(observation, first)
        return result

    def _check(self, observation: Observation, first: Control) -> None:
        lim, t, eps = self.problem.limits, observation.time, 1e-9
        for what, ok in (("v outside [0, v_max]", (first.v >= -eps) & (first.v <= lim.v_max + eps)),
                         ("|omega| above omega_max", np.abs(first.omega) <= lim.omega_max + eps),
                         ("|u| above u_max", np.abs(first.u) <= lim.u_max + eps),
                         ("an input that is not finite", np.isfinite(first.v) & np.isfinite(first.omega)
                          & np.isfinite(first.u))):
            if not ok.all():
                i = int(np.flatnonzero(~ok)[0])
                raise PluginFailure(f"planner {self.label!r} returned {what} for UAV {i} at t={t:.2f} s")
        for i in range(len(first.v)):
            one = Control(first.v[i:i + 1], first.omega[i:i + 1], first.u[i:i + 1])
            for rule, ok in zip(("(2) altitude band", "(3) separation", "(4) terrain clearance"),
                                self.filter.masks(i, observation.uavs, one, first)):
                if not ok.all():
                    raise PluginFailure(f"planner {self.label!r}: UAV {i}'s input at t={t:.2f} s breaks {rule} "
                                        "within the period")


def make_planner(problem: PlanningProblem, terrain: Terrain) -> Planner:
    """The planner ``problem.planner.name`` names (``PlannerNotFound``, a ValueError, if none);
    a plugin comes wrapped in ``CheckedPlanner``."""
    name = problem.planner.name
    factory = resolve(name)
    if name in REGISTRY:
        return factory(problem, terrain)
    try:
        planner = factory(problem, terrain)
    except Exception as exc:
        raise PlannerNotFound(f"planner {name!r}: building it raised {type(exc).__name__}: "
                              f"{' '.join(str(exc).split())}") from None
    if not callable(getattr(planner, "plan", None)):
        raise PlannerNotFound(f"planner {name!r}: what it builds has no plan(observation) method")
    return CheckedPlanner(planner, name, problem, terrain)
