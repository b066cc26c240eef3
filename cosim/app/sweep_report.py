"""A sweep's report, drawn from ``results.csv`` only: ``summary.md`` and figures.

Runs are grouped by their group and every axis value except the seed; for each
such cell and metric the report gives the mean over the finished runs (seeds),
the sample standard deviation and a 95 % confidence interval of the mean,
``mean +- t(0.975, n-1) sd / sqrt(n)`` (Student's t; none for n = 1).  Failed runs
are counted per cell and listed with their errors.

Figures (``fig_<group>_<axis>.png``): for each numeric axis with more than one
value, each reported metric against the axis, one line per planner (and per
combination of the other non-seed axes) with its confidence band; a group with
no such axis gets a bar chart per planner with the intervals as error bars.

Where a group compares planners over seeds (and nothing else varies), ``summary.md`` also
pairs them seed by seed: the first planner minus each other, mean difference with its
confidence interval, and on how many seeds the first is ahead.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..config.summary import LABELS, REPORTED
from ..config.sweep import NUMERIC_AXES, Sweep, format_value
from .sweep import read_results


@dataclass(frozen=True)
class Estimate:
    """Mean, sample standard deviation and 95 % confidence interval of n values."""

    n: int
    mean: float
    sd: float
    low: float
    high: float

    @staticmethod
    def of(values: list[float]) -> "Estimate":
        x = np.array([v for v in values if math.isfinite(v)], dtype=float)
        n = len(x)
        if n == 0:
            return Estimate(0, math.nan, math.nan, math.nan, math.nan)
        mean = float(x.mean())
        if n == 1:
            return Estimate(1, mean, math.nan, math.nan, math.nan)
        sd = float(x.std(ddof=1))
        from scipy import stats  # heavy (0.6 s): only when a report is written

        half = float(stats.t.ppf(0.975, n - 1)) * sd / math.sqrt(n)
        return Estimate(n, mean, sd, mean - half, mean + half)

    def cell(self) -> str:
        if self.n == 0:
            return "n/a"
        if self.n == 1:
            return f"{self.mean:.4g}"
        return f"{self.mean:.4g} ± {self.sd:.2g} [{self.low:.4g}, {self.high:.4g}]"


@dataclass(frozen=True)
class Cell:
    """The runs of one group with the same values on every axis but the seed."""

    group: str
    values: tuple[tuple[str, str], ...]
    rows: tuple[dict, ...]
    failed: int

    def estimate(self, metric: str) -> Estimate:
        return Estimate.of([float(r[metric]) for r in self.rows])


def cells(sweep: Sweep, rows: list[dict]) -> list[Cell]:
    """Rows grouped into cells, in the sweep's run order."""
    by_key = {r["run"]: r for r in rows}
    order: list[tuple] = []
    members: dict[tuple, list] = {}
    for spec in sweep.runs:
        values = (("planner", spec.planner),) + tuple((n, format_value(v)) for n, v in spec.params
                                                     if n not in ("seed", "planner"))
        ident = (spec.group, values)
        if ident not in members:
            order.append(ident)
            members[ident] = []
        if spec.key in by_key:
            members[ident].append(by_key[spec.key])
    return [Cell(g, v, tuple(r for r in members[(g, v)] if r["status"] == "ok"),
                 sum(r["status"] != "ok" for r in members[(g, v)])) for g, v in order]


def write_summary(sweep: Sweep, out: Path, command: str = "") -> Path:
    """DIR/summary.md: one table per group, one row per cell, one column per metric."""
    rows = read_results(out / "results.csv")
    found = cells(sweep, rows)
    ok = sum(len(c.rows) for c in found)
    failed = sum(c.failed for c in found)
    lines = [f"# Sweep {sweep.name}", ""]
    if sweep.description:
        lines += [sweep.description, ""]
    lines += [f"{ok} runs finished, {failed} failed, of {len(sweep.runs)}." + (f" Command: `{command}`" if command
                                                                               else ""), "",
              "Each cell: mean ± sample standard deviation [95 % confidence interval of the mean, Student's t] "
              "over the seeds that finished.", ""]
    for group in dict.fromkeys(c.group for c in found):
        mine = [c for c in found if c.group == group]
        axes = _varying(mine) or ["planner"]
        fixed = [f"{n} = {v}" for n, v in mine[0].values if n not in axes]
        seeds = sorted({dict(s.params)["seed"] for s in sweep.runs if s.group == group and "seed" in dict(s.params)})
        lines += [f"## {group}", ""]
        if fixed or seeds:
            lines += [", ".join(fixed + ([f"seeds {seeds[0]}..{seeds[-1]} ({len(seeds)})"] if seeds else [])), ""]
        lines += ["| " + " | ".join(axes + ["runs", "failed"] + [LABELS[m] for m in REPORTED]) + " |",
                  "|" + "---|" * (len(axes) + 2 + len(REPORTED))]
        for c in mine:
            values = dict(c.values)
            lines.append("| " + " | ".join([values[n] for n in axes] + [str(len(c.rows)), str(c.failed)]
                                           + [c.estimate(m).cell() for m in REPORTED]) + " |")
        lines.append("")
        lines += paired(mine)
    errors = [r for r in rows if r["status"] != "ok" and r["run"] in {s.key for s in sweep.runs}]
    if errors:
        lines += ["## Failed runs", ""] + [f"- `{r['run']}`: {r['error']}" for r in errors] + [""]
    path = out / "summary.md"
    path.write_text("\n".join(lines))
    return path


#: metrics compared seed by seed in ``paired``
PAIRED = ("objective", "worst_seen_fraction", "mean_seen_fraction", "occluded_share", "longest_unseen",
          "longest_unseen_mean", "unseen_interval_mean", "idle_time_max")
#: those of them where lower is better
LOWER_BETTER = frozenset(("occluded_share", "longest_unseen", "longest_unseen_mean", "unseen_interval_mean",
                          "idle_time_max"))


def paired(group: list[Cell]) -> list[str]:
    """Where a group compares planners over the same seeds: the first planner minus each other,
    seed by seed (the same initial state and traffic), mean difference [95 % CI, Student's t]
    and on how many seeds the first is ahead (for the ``LOWER_BETTER`` metrics: lower)."""
    planners = list(dict.fromkeys(dict(c.values)["planner"] for c in group))
    rest = {tuple((n, v) for n, v in c.values if n != "planner") for c in group}
    seeded = all(r.get("seed") not in (None, "") for c in group for r in c.rows)
    if len(planners) < 2 or len(rest) != 1 or not seeded:  # planners compared over seeds, nothing else varies
        return []
    by_planner = {dict(c.values)["planner"]: {r["seed"]: r for r in c.rows} for c in group}
    first = planners[0]
    out = [f"Paired by seed: {first} minus each other planner (mean difference [95 % CI]; ahead on: seeds "
           f"where {first} is better, lower being better for the occluded share, unseen times and idle time).",
           "", "| " + " | ".join(["planner"] + [LABELS[m] for m in PAIRED]) + " |", "|" + "---|" * (1 + len(PAIRED))]
    for other in planners[1:]:
        seeds = sorted(set(by_planner[first]) & set(by_planner[other]), key=int)
        cells_ = []
        for m in PAIRED:
            d = [float(by_planner[first][k][m]) - float(by_planner[other][k][m]) for k in seeds]
            d = [x for x in d if math.isfinite(x)]
            e = Estimate.of(d)
            ahead = sum((x < 0) if m in LOWER_BETTER else (x > 0) for x in d)
            cells_.append("n/a" if e.n == 0 else f"{e.mean:+.3g} [{e.low:+.3g}, {e.high:+.3g}], ahead on {ahead}/{e.n}")
        out.append(f"| {other} | " + " | ".join(cells_) + " |")
    return out + [""]


def draw_figures(sweep: Sweep, out: Path, metrics: tuple[str, ...] = ("objective", "worst_seen_fraction",
                                                                      "energy")) -> list[Path]:
    """The figures described in the module docstring; returns their paths."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    found = cells(sweep, read_results(out / "results.csv"))
    written = []
    for group in dict.fromkeys(c.group for c in found):
        mine = [c for c in found if c.group == group]
        varying = _varying(mine)
        numeric = [n for n in varying if n in NUMERIC_AXES]
        for axis in numeric or ["planner"]:
            fig, axes = plt.subplots(1, len(metrics), figsize=(4.2 * len(metrics), 3.6), squeeze=False)
            lines: dict[tuple, list[Cell]] = {}
            for c in mine:
                label = tuple((n, v) for n, v in c.values if n != axis and n in varying or n == "planner")
                lines.setdefault(label, []).append(c)
            for k, metric in enumerate(metrics):
                ax = axes[0, k]
                for index, (label, members) in enumerate(lines.items()):
                    name = ", ".join(v if n == "planner" else f"{n}={v}" for n, v in label
                                     if n != axis or axis == "planner")
                    est = [m.estimate(metric) for m in members]
                    if axis == "planner":
                        ax.bar(index, est[0].mean, color=f"C{index}", label=name,
                               yerr=[[est[0].mean - est[0].low], [est[0].high - est[0].mean]]
                               if est[0].n > 1 else None, capsize=4)
                        continue
                    x = [float(dict(m.values)[axis]) for m in members]
                    order = np.argsort(x)
                    xs = np.array(x)[order]
                    ax.plot(xs, [est[i].mean for i in order], marker="o", color=f"C{index}", label=name)
                    ax.fill_between(xs, [est[i].low for i in order], [est[i].high for i in order],
                                    color=f"C{index}", alpha=0.2, lw=0)
                if axis == "planner":
                    ax.set_xticks(range(len(lines)), [", ".join(v for n, v in lab) for lab in lines], fontsize=8)
                else:
                    ax.set_xlabel(axis)
                    if axis == "gamma" and min(float(dict(m.values)[axis]) for m in mine) >= 0:
                        ax.set_xscale("symlog", linthresh=_linthresh(mine, axis))
                ax.set_ylabel(LABELS[metric], fontsize=8)
                ax.grid(alpha=0.3)
            axes[0, 0].legend(fontsize=7)
            fig.suptitle(f"sweep {sweep.name}, {group}: mean and 95 % confidence interval over seeds", fontsize=9)
            fig.tight_layout()
            path = out / f"fig_{group}_{axis}.png"
            fig.savefig(path, dpi=110)
            plt.close(fig)
            written.append(path)
    return written


def _varying(mine: list[Cell]) -> list[str]:
    """The axes (and planner) that take more than one value among these cells."""
    return [n for n, _ in mine[0].values if len({dict(c.values)[n] for c in mine}) > 1]


def _linthresh(mine: list[Cell], axis: str) -> float:
    positive = [float(dict(c.values)[axis]) for c in mine if float(dict(c.values)[axis]) > 0]
    return min(positive) if positive else 1.0
