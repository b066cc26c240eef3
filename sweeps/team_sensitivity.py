"""The team study's conclusion under other age weights (``sweeps/team_sensitivity.toml``).

    python sweeps/team_sensitivity.py TEAM_DIR SENSITIVITY_DIR

TEAM_DIR: the output of ``cosim sweep sweeps/team.toml``; SENSITIVITY_DIR: of
``cosim sweep sweeps/team_sensitivity.toml``.  Prints, per scenario and age weight (1: the
team sweep's own team runs), the team planner's means of (7), mean seen and longest unseen,
and its paired differences (seed by seed, mean [95 % CI]) against every other planner of the
team sweep, with the verdict per metric ("better", "worse", "~": the CI contains 0), and
whether it is at least as good as each on all three and strictly better than each on one
(the issue's target).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from team_figures import PLANNERS, SCENARIOS  # noqa: E402

from cosim.app.sweep import read_results  # noqa: E402
from cosim.app.sweep_report import Estimate  # noqa: E402

METRICS = (("objective", "(7)", True), ("mean_seen_fraction", "mean seen", True),
           ("longest_unseen", "longest unseen [s]", False))


def verdict(e: Estimate, higher: bool) -> str:
    if not (e.low > 0 or e.high < 0):
        return "~"
    return "better" if (e.low > 0) == higher else "worse"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("team_dir", type=Path)
    parser.add_argument("sensitivity_dir", type=Path)
    args = parser.parse_args()
    base = [r for r in read_results(args.team_dir / "results.csv") if r["status"] == "ok"]
    extra = [r for r in read_results(args.sensitivity_dir / "results.csv") if r["status"] == "ok"]

    def runs(rows, group, planner, **axes):
        return {r["seed"]: r for r in rows if r["group"] == group and r["planner"] == planner
                and all(float(r[k]) == v for k, v in axes.items())}

    weights = sorted({float(r["age_weight"]) for r in extra} | {1.0})
    print("| scenario | age weight | team minus | " + " | ".join(label for _, label, _ in METRICS) + " |")
    print("|---|---|---|" + "---|" * len(METRICS))
    summary = []
    for scenario in SCENARIOS:
        for w in weights:
            team = runs(base, scenario, "team") if w == 1.0 else runs(extra, scenario, "team", age_weight=w)
            if not team:
                continue
            means = [Estimate.of([float(r[m]) for r in team.values()]).mean for m, _, _ in METRICS]
            print(f"| {scenario} | {w:g} | (means, {len(team)} seeds) | "
                  + " | ".join(f"{m:.3g}" for m in means) + " |")
            dominated_by = []
            for label, suffix, planner in PLANNERS[1:]:
                other = runs(base, scenario + suffix, planner)
                seeds = sorted(set(team) & set(other), key=int)
                cells, verdicts = [], []
                for metric, _, higher in METRICS:
                    e = Estimate.of([float(team[s][metric]) - float(other[s][metric]) for s in seeds])
                    verdicts.append(verdict(e, higher))
                    cells.append(f"{e.mean:+.3g} [{e.low:+.3g}, {e.high:+.3g}] {verdicts[-1]}")
                if "worse" in verdicts or "better" not in verdicts:
                    dominated_by.append(label)
                print(f"| {scenario} | {w:g} | {label} | " + " | ".join(cells) + " |")
            summary.append((scenario, w, dominated_by))
    print()
    print("| scenario | age weight | target met (>= every planner on all three, > on one) | not against |")
    print("|---|---|---|---|")
    for scenario, w, missed in summary:
        print(f"| {scenario} | {w:g} | {'yes' if not missed else 'no'} | {', '.join(missed) or '-'} |")


if __name__ == "__main__":
    main()
