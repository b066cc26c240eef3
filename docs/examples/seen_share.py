"""Notebook-style: run a scenario through the Python API and plot the share of targets seen
against time, for two planners.

    python docs/examples/seen_share.py [DURATION_S] [OUT.png]      # from the repository's root
"""

import sys

import matplotlib
import numpy as np

import cosim.api as cosim

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

duration = float(sys.argv[1]) if len(sys.argv) > 1 else 60.0
out = sys.argv[2] if len(sys.argv) > 2 else "seen_share.png"

fig, ax = plt.subplots(figsize=(7, 3.5))
for planner in ("mpc", "nearest"):
    run = cosim.run("networks/hills/scenario.toml", planner=planner, duration=duration)
    t, seen = run.vehicles["t"], run.vehicles["observed"]    # one entry per (sample, vehicle)
    times = np.unique(t)
    share = np.array([seen[t == s].mean() for s in times])
    ax.plot(times, share, label=f"{planner}: mean seen {run.summary.mean_seen_fraction:.2f}")
ax.set_xlabel("t [s]")
ax.set_ylabel("share of targets seen")
ax.legend()
fig.tight_layout()
fig.savefig(out, dpi=100)
print(f"wrote {out}")
