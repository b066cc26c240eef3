"""Figures of the terrain study from its sweep output (``cosim sweep sweeps/terrain.toml --out DIR``).

    python sweeps/terrain_figures.py DIR --out docs/terrain

- ``objective_vs_N.png``: objective (7) of the MPC against the horizon N, mean and 95 %
  confidence band over the seeds, in the canyon and in Case 2 (N = 3 from the planner
  groups, N = 4..6 from the horizon groups), with Voronoi tracking's band for reference;
- ``seen_per_planner.png``: worst and mean seen fraction and the occluded share per
  planner and scenario, mean and 95 % confidence interval;
- ``canyon_mpc.png``, ``canyon_standoff.png``: top-down pictures of seed 0 in the canyon
  (``cosim plot``).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from cosim.app.figures import topdown  # noqa: E402
from cosim.app.sweep import read_results  # noqa: E402
from cosim.app.sweep_report import Estimate  # noqa: E402

SCENARIOS = ("canyon", "urban", "urban-wide", "case2", "case3")
PLANNERS = ("mpc", "mpc-nolos", "voronoi", "standoff", "nearest")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sweep_dir", type=Path)
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args()
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = [r for r in read_results(args.sweep_dir / "results.csv") if r["status"] == "ok"]
    args.out.mkdir(parents=True, exist_ok=True)

    def est(group, metric, **match):
        return Estimate.of([float(r[metric]) for r in rows if r["group"] == group
                            and all(r.get(k) == v for k, v in match.items())])

    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, scenario in zip(axes, ("canyon", "case2")):
        Ns = [3, 4, 5, 6]
        points = [est(scenario, "objective", planner="mpc")] + \
                 [est(f"{scenario}-horizon", "objective", N=str(n)) for n in Ns[1:]]
        mean = [p.mean for p in points]
        ax.plot(Ns, mean, "o-", label="MPC (N = 3: its mode; N > 3: bounded)")
        ax.fill_between(Ns, [p.low for p in points], [p.high for p in points], alpha=0.25)
        v = est(scenario, "objective", planner="voronoi")
        ax.axhspan(v.low, v.high, color="C1", alpha=0.2, label="Voronoi (95 % CI)")
        ax.axhline(v.mean, color="C1", lw=1)
        ax.set_xticks(Ns)
        ax.set_xlabel("horizon N (steps of h = 1 s)")
        ax.set_ylabel("objective (7), accumulated")
        ax.set_title(f"{scenario}: {points[0].n} seeds, mean and 95 % CI", fontsize=9)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(args.out / "objective_vs_N.png", dpi=110)
    plt.close(fig)

    metrics = (("worst_seen_fraction", "worst vehicle's seen fraction"), ("mean_seen_fraction", "mean seen fraction"),
               ("occluded_share", "share of in-cone samples occluded"))
    fig, axes = plt.subplots(1, 3, figsize=(15, 4))
    width = 0.16
    for ax, (metric, label) in zip(axes, metrics):
        for k, planner in enumerate(PLANNERS):
            e = [est(s, metric, planner=planner) for s in SCENARIOS]
            x = np.arange(len(SCENARIOS)) + (k - 2) * width
            ax.bar(x, [p.mean for p in e], width, label=planner,
                   yerr=[[p.mean - p.low for p in e], [p.high - p.mean for p in e]], capsize=2)
        ax.set_xticks(np.arange(len(SCENARIOS)), SCENARIOS)
        ax.set_ylabel(label)
    axes[0].legend(fontsize=7)
    fig.suptitle("per planner and scenario: mean and 95 % CI over the seeds", fontsize=10)
    fig.tight_layout()
    fig.savefig(args.out / "seen_per_planner.png", dpi=110)
    plt.close(fig)

    for planner in ("mpc", "standoff"):
        run = next((args.sweep_dir / "runs" / "canyon").glob(f"seed=0_planner={planner}_*"))
        topdown(run, args.out / f"canyon_{planner}.png", title=f"canyon, seed 0: {planner}")
    print(f"wrote the figures in {args.out}")


if __name__ == "__main__":
    main()
