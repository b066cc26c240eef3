"""The paper's experiments (Sec. IV), headless: ``cosim experiments [--out DIR] [--jobs N]``.

- Case 1 (``networks/case1``, 2 UAVs, 5 vehicles): the MPC for several gamma; the
  paper's Fig. 4 trade-off (flatter paths, less energy, lower surveillance terms).
- Case 2 (``networks/case2``, 2 UAVs) and Case 3 (``networks/case3``, 3 UAVs),
  gamma = 0.001: MPC, Voronoi and standoff from identical initial conditions
  (its Figs. 5 and 6).

Every run writes its own run directory under DIR; ``results.csv`` and
``results.md`` hold one row per run, and the figures are drawn from the run
directories only (``uavs.csv``, ``vehicles.csv``, ``objective.csv``).
"""

from __future__ import annotations

import csv
import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..config.scenario import scenarios_dir
from ..config.summary import METRICS
from ..config.sweep import resolve
from ..errors import InputError
from .run import BatchRun, run_batch

CASE1_GAMMAS = (0.0, 0.001, 0.003, 0.01, 0.03)
METHODS = ("mpc", "voronoi", "standoff")
COLUMNS = ["case", "planner", "gamma", "uavs", *METRICS]


@dataclass(frozen=True)
class Job:
    case: str
    planner: str
    gamma: float | None
    run_dir: Path

    @property
    def scenario_path(self) -> Path:
        return scenarios_dir() / self.case / "scenario.toml"

    def batch_run(self) -> BatchRun:
        params = (("planner", self.planner),) + ((("gamma", self.gamma),) if self.gamma is not None else ())
        return BatchRun(self.scenario_path, params, self.run_dir)


def plan_jobs(out: Path) -> list[Job]:
    out = Path(out)
    todo = [Job("case1", "mpc", g, out / "case1" / f"gamma-{g:g}") for g in CASE1_GAMMAS]
    for case in ("case2", "case3"):
        todo += [Job(case, m, None, out / case / m) for m in METHODS]
    return todo


def run_experiments(out: Path, jobs: int = 1, overwrite: bool = False, quiet: bool = False) -> list[dict]:
    """Run every case, write the table and the figures; returns the rows.  Without
    ``overwrite`` an existing run directory of a case is bad input (nothing runs)."""
    out = Path(out)
    todo = plan_jobs(out)
    scenarios = [resolve(job.scenario_path, job.batch_run().params) for job in todo]  # validates every case
    if not overwrite:
        for job in todo:
            if job.run_dir.is_dir() and any(job.run_dir.iterdir()):
                raise InputError(job.run_dir, "--out", "run directory exists and is not empty (use --overwrite)")
    out.mkdir(parents=True, exist_ok=True)
    say = (lambda *a: None) if quiet else print
    rows: list[dict] = []

    def collect(run: BatchRun, row: dict) -> None:
        job, scenario = todo[len(rows)], scenarios[len(rows)]
        if row["status"] != "ok":
            raise RuntimeError(f"{job.case} {job.planner}: {row['error']}")
        rows.append({**{m: row[m] for m in METRICS}, "case": job.case, "planner": job.planner,
                     "gamma": scenario.objective.gamma, "uavs": scenario.uav_count})
        say(f"cosim experiments: {job.case} {job.planner} gamma={scenario.objective.gamma:g} done")

    run_batch([job.batch_run() for job in todo], jobs=jobs, on_row=collect)
    write_table(out, rows)
    draw_figures(out, todo)
    say(f"cosim experiments: wrote {out / 'results.md'}, {out / 'results.csv'} and the figures")
    return rows


def write_table(out: Path, rows: list[dict]) -> None:
    with open(out / "results.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        for r in rows:
            w.writerow({k: r[k] for k in COLUMNS})
    shown = ["case", "planner", "gamma", "objective", "coverage", "pairwise", "energy_term", "energy",
             "worst_seen_fraction", "mean_distance_seen", "planner_time_mean"]
    lines = ["| " + " | ".join(shown) + " |", "|" + "---|" * len(shown)]
    for r in rows:
        cells = [f"{r[k]:.4g}" if isinstance(r[k], float) else str(r[k]) for k in shown]
        lines.append("| " + " | ".join(cells) + " |")
    (out / "results.md").write_text("\n".join(lines) + "\n")


# ----------------------------------------------------------------------- figures
def _read(path: Path) -> list[dict]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _paths(run_dir: Path):
    uavs: dict[int, list] = {}
    for r in _read(run_dir / "uavs.csv"):
        uavs.setdefault(int(r["uav"]), []).append((float(r["x"]), float(r["y"]), float(r["z"])))
    cars: dict[str, list] = {}
    for r in _read(run_dir / "vehicles.csv"):
        cars.setdefault(r["vehicle"], []).append((float(r["x"]), float(r["y"]), float(r["z"])))
    return ({k: np.array(v) for k, v in uavs.items()}, {k: np.array(v) for k, v in cars.items()})


def _draw_paths(ax, run_dir: Path, title: str) -> None:
    uavs, cars = _paths(run_dir)
    for path in cars.values():
        ax.plot(path[:, 0], path[:, 1], path[:, 2], color="0.5", lw=0.8)
    for i, path in sorted(uavs.items()):
        ax.plot(path[:, 0], path[:, 1], path[:, 2], lw=1.6, label=f"UAV {i}")
        ax.scatter(*path[0], marker="o", s=12)
    ax.set_title(title, fontsize=9)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")


def draw_figures(out: Path, todo: list[Job]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    case1 = [j for j in todo if j.case == "case1"]
    fig = plt.figure(figsize=(4 * len(case1), 4))
    for k, job in enumerate(case1):
        _draw_paths(fig.add_subplot(1, len(case1), k + 1, projection="3d"), job.run_dir, f"gamma = {job.gamma:g}")
    fig.tight_layout()
    fig.savefig(out / "case1_paths.png", dpi=110)
    plt.close(fig)

    summaries = [json.loads((j.run_dir / "summary.json").read_text()) for j in case1]
    gammas = [j.gamma for j in case1]
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for key, label in (("coverage", "min_j integral Lc_j"), ("pairwise", "beta sum Lc_ij"),
                       ("energy_term", "gamma * energy"), ("objective", "objective (7)")):
        axes[0].plot(range(len(gammas)), [s[key] for s in summaries], marker="o", label=label)
    axes[1].plot(range(len(gammas)), [s["energy"] for s in summaries], marker="o", color="C3")
    for ax in axes:
        ax.set_xticks(range(len(gammas)), [f"{g:g}" for g in gammas])
        ax.set_xlabel("gamma")
    axes[0].set_ylabel("accumulated over the run")
    axes[0].legend(fontsize=8)
    axes[1].set_ylabel("energy: integral of sum_i |v|+|omega|+|u|")
    fig.suptitle("Case 1: surveillance against energy")
    fig.tight_layout()
    fig.savefig(out / "case1_terms.png", dpi=110)
    plt.close(fig)

    for case in ("case2", "case3"):
        runs = [j for j in todo if j.case == case]
        fig = plt.figure(figsize=(16, 4))
        for k, job in enumerate(runs):
            _draw_paths(fig.add_subplot(1, len(runs) + 1, k + 1, projection="3d"), job.run_dir, job.planner)
        ax = fig.add_subplot(1, len(runs) + 1, len(runs) + 1)
        for job in runs:
            steps = _read(job.run_dir / "objective.csv")
            t = [float(r["t"]) for r in steps]
            total, acc = [], 0.0
            for r in steps:
                acc += float(r["objective"])
                total.append(acc)
            ax.plot(t, total, label=job.planner)
        ax.set_xlabel("t [s]")
        ax.set_ylabel("objective (7), accumulated")
        ax.legend(fontsize=8)
        fig.suptitle(f"{case}: paths per method and objective over time")
        fig.tight_layout()
        fig.savefig(out / f"{case}_paths_objective.png", dpi=110)
        plt.close(fig)
