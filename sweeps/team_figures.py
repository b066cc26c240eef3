"""The team study's table and figure from its sweep output (``cosim sweep sweeps/team.toml --out DIR``).

    python sweeps/team_figures.py DIR --out docs/team

- prints, per scenario, each planner's mean [95 % CI] of (7), mean seen, worst seen, longest
  unseen (max over targets), mean longest unseen per target, mean revisit and idle time, and
  the paired differences team minus each other planner (seed by seed; the team planner's runs
  of the scenario's first group against the MPC's of the -terminal and -age groups) with their 95 % CIs and
  a verdict per metric: "better", "worse" or "not distinguishable" (the CI contains 0);
- ``seen_vs_unseen.png``: mean seen fraction against the longest unseen time, one point per
  planner (mean and 95 % CI over the seeds), one panel per scenario.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from cosim.app.sweep import read_results  # noqa: E402
from cosim.app.sweep_report import Estimate  # noqa: E402

SCENARIOS = ("hills40", "canyon", "urban", "berlin", "braunschweig")
#: (label, group suffix, planner)
PLANNERS = (("team", "", "team"), ("assign", "", "assign"), ("nearest", "", "nearest"),
            ("voronoi", "", "voronoi"), ("standoff", "", "standoff"), ("mpc", "", "mpc"),
            ("mpc k=1", "-terminal", "mpc"), ("mpc eta=0.05", "-age", "mpc"))
METRICS = (("objective", "(7)", True), ("mean_seen_fraction", "mean seen", True),
           ("worst_seen_fraction", "worst seen", True), ("longest_unseen", "longest unseen [s]", False),
           ("longest_unseen_mean", "mean longest unseen [s]", False),
           ("unseen_interval_mean", "mean revisit [s]", False), ("idle_time_max", "idle [s]", False))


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

    def runs(scenario, suffix, planner):
        return {r["seed"]: r for r in rows if r["group"] == scenario + suffix and r["planner"] == planner}

    print("| scenario | planner | " + " | ".join(label for _, label, _ in METRICS) + " |")
    print("|---|---|" + "---|" * len(METRICS))
    for scenario in SCENARIOS:
        for label, suffix, planner in PLANNERS:
            mine = runs(scenario, suffix, planner)
            cells = []
            for metric, _, _ in METRICS:
                e = Estimate.of([float(r[metric]) for r in mine.values()])
                cells.append(f"{e.mean:.3g} [{e.low:.3g}, {e.high:.3g}]" if e.n > 1 else "n/a")
            print(f"| {scenario} | {label} ({len(mine)}) | " + " | ".join(cells) + " |")
    print()
    print("Paired, team minus each planner (mean [95 % CI]; better / worse / ~ = not distinguishable):")
    print()
    print("| scenario | team minus | " + " | ".join(label for _, label, _ in METRICS) + " |")
    print("|---|---|" + "---|" * len(METRICS))
    for scenario in SCENARIOS:
        for label, suffix, planner in PLANNERS[1:]:
            team, other = runs(scenario, "", "team"), runs(scenario, suffix, planner)
            seeds = sorted(set(team) & set(other), key=int)
            cells = []
            for metric, _, higher in METRICS:
                e = Estimate.of([float(team[s][metric]) - float(other[s][metric]) for s in seeds])
                verdict = "~" if not (e.low > 0 or e.high < 0) else \
                    ("better" if (e.low > 0) == higher else "worse")
                cells.append(f"{e.mean:+.3g} [{e.low:+.3g}, {e.high:+.3g}] {verdict}")
            print(f"| {scenario} | {label} | " + " | ".join(cells) + " |")

    fig, axes = plt.subplots(1, len(SCENARIOS), figsize=(4.0 * len(SCENARIOS), 3.8), squeeze=False)
    for ax, scenario in zip(axes[0], SCENARIOS):
        for k, (label, suffix, planner) in enumerate(PLANNERS):
            mine = list(runs(scenario, suffix, planner).values())
            seen = Estimate.of([float(r["mean_seen_fraction"]) for r in mine])
            unseen = Estimate.of([float(r["longest_unseen"]) for r in mine])
            if seen.n < 2:
                continue
            ax.errorbar(unseen.mean, seen.mean, xerr=[[unseen.mean - unseen.low], [unseen.high - unseen.mean]],
                        yerr=[[seen.mean - seen.low], [seen.high - seen.mean]], fmt="o", color=f"C{k}",
                        label=label, capsize=3)
        ax.set_title(scenario, fontsize=10)
        ax.set_xlabel("longest unseen [s] (max over targets)")
        ax.set_ylabel("mean seen fraction")
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=7)
    fig.suptitle("per planner: mean and 95 % CI over 20 seeds (up and left is better)", fontsize=10)
    fig.tight_layout()
    fig.savefig(args.out / "seen_vs_unseen.png", dpi=110)
    plt.close(fig)
    print(f"\nwrote {args.out / 'seen_vs_unseen.png'}", file=sys.stderr)


if __name__ == "__main__":
    main()
