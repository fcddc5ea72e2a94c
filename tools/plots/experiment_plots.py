#!/usr/bin/env python3
"""Plots of a scheduler-policy experiment (`verge experiment`).

usage: experiment_plots.py DIR NAME
Reads DIR/summary.csv and DIR/frames.csv; writes DIR/utility.png (realised
and predicted utility per frame by policy, with 95 % intervals) and
DIR/running.png (running mean of the realised utility over frames).
"""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    folder, name = sys.argv[1], sys.argv[2]
    with open(f"{folder}/summary.csv") as f:
        rows = list(csv.DictReader(f))
    labels = [f"{r['policy']}\n{r['profiles']}" for r in rows]
    mean = [float(r["realised_mean"]) for r in rows]
    err = [[m - float(r["realised_ci_low"]) for m, r in zip(mean, rows)],
           [float(r["realised_ci_high"]) - m for m, r in zip(mean, rows)]]
    pred = [float(r["predicted_mean"]) for r in rows]
    fig, ax = plt.subplots(figsize=(max(6, 1.3 * len(rows)), 4))
    x = range(len(rows))
    ax.bar([i - 0.2 for i in x], mean, 0.4, yerr=err, capsize=3, label="realised (95 % CI)")
    ax.bar([i + 0.2 for i in x], pred, 0.4, alpha=0.6, label="predicted")
    ax.set_xticks(list(x))
    ax.set_xticklabels(labels, fontsize=8)
    ax.set_ylabel("weighted utility per frame")
    ax.set_title(f"experiment {name}")
    ax.legend()
    fig.tight_layout()
    fig.savefig(f"{folder}/utility.png", dpi=120)

    series = defaultdict(lambda: defaultdict(list))
    with open(f"{folder}/frames.csv") as f:
        for r in csv.DictReader(f):
            series[(r["policy"], r["profiles"])][int(r["frame"])].append(float(r["realised"]))
    fig, ax = plt.subplots(figsize=(7, 4))
    for (policy, profiles), by_frame in sorted(series.items()):
        frames = sorted(by_frame)
        total, run = 0.0, []
        for i, fr in enumerate(frames):
            total += sum(by_frame[fr]) / len(by_frame[fr])
            run.append(total / (i + 1))
        ax.plot(frames, run, label=f"{policy} ({profiles})")
    ax.set_xlabel("frame")
    ax.set_ylabel("running mean realised utility")
    ax.set_title(f"experiment {name}")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(f"{folder}/running.png", dpi=120)


if __name__ == "__main__":
    main()
