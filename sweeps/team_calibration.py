"""The team planner's settings from the calibration sweep (``cosim sweep sweeps/team_calibration.toml --out DIR``).

    python sweeps/team_calibration.py DIR [--axes pull,climb,team_age]

Prints, per group and setting (the values of ``--axes``; default pull, climb, team_age), the
means over the seeds of (7), mean seen and longest unseen, each setting's rank on each (1:
best; (7) and mean seen higher is better, longest unseen lower), and the settings by their
mean rank over the groups and the three metrics: the first one is the one sweeps/team.toml
uses (the rule the sweep files state; ties are listed in the axes' order).
"""

from __future__ import annotations

import argparse
import sys
from collections import defaultdict
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from cosim.app.sweep import read_results  # noqa: E402

AXES = ("pull", "climb", "team_age")
#: (column, label, higher is better)
METRICS = (("objective", "(7)", True), ("mean_seen_fraction", "mean seen", True),
           ("longest_unseen", "longest unseen [s]", False))


def value(text: str) -> float | str:
    """An axis value as a number where it is one (a name, such as a layer, otherwise)."""
    try:
        return float(text)
    except ValueError:
        return text


def show(v: float | str) -> str:
    return f"{v:.4g}" if isinstance(v, float) else v


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sweep_dir", type=Path)
    parser.add_argument("--axes", default=",".join(AXES), help="the swept axes, comma-separated")
    args = parser.parse_args()
    axes = tuple(args.axes.split(","))
    rows = [r for r in read_results(args.sweep_dir / "results.csv") if r["status"] == "ok"]
    groups = sorted({r["group"] for r in rows})
    runs = defaultdict(list)
    for r in rows:
        runs[r["group"], tuple(value(r[a]) for a in axes)].append(r)
    settings = sorted({k[1] for k in runs})
    ranks = defaultdict(list)
    print("| group | " + " | ".join(axes) + " | seeds | " + " | ".join(f"{m} (rank)" for _, m, _ in METRICS) + " |")
    print("|---|" + "---|" * len(axes) + "---|" + "---|" * len(METRICS))
    for g in groups:
        means = {s: [np.mean([float(r[c]) for r in runs[g, s]]) for c, _, _ in METRICS] for s in settings}
        cells = {s: [] for s in settings}
        for m, (_, _, higher) in enumerate(METRICS):
            order = sorted(settings, key=lambda s: -means[s][m] if higher else means[s][m])
            for s in settings:
                rank = 1 + sum((means[o][m] > means[s][m]) if higher else (means[o][m] < means[s][m]) for o in order)
                ranks[s].append(rank)
                cells[s].append(f"{means[s][m]:.4g} ({rank})")
        for s in settings:
            values = " | ".join(show(v) for v in s)
            print(f"| {g} | {values} | {len(runs[g, s])} | " + " | ".join(cells[s]) + " |")
    print()
    print("| " + " | ".join(axes) + " | mean rank |")
    print("|" + "---|" * (len(axes) + 1))
    for s in sorted(settings, key=lambda s: (np.mean(ranks[s]), s)):
        print("| " + " | ".join(show(v) for v in s) + f" | {np.mean(ranks[s]):.2f} |")


if __name__ == "__main__":
    main()
