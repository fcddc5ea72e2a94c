#!/usr/bin/env python3
"""Histogram of simulated perception-action cycle durations, coloured by the
size of the vergence adjustment (the paper's Figure 6).

usage: timing_histogram.py CYCLES.csv OUT.png [SCHEDULE_S]
The CSV is written by `verge sim timing` (columns adjustment_deg, duration_s, ...).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    src, out = sys.argv[1], sys.argv[2]
    schedule = float(sys.argv[3]) if len(sys.argv) > 3 else 0.7
    by_size = {}
    with open(src, newline="") as f:
        for row in csv.DictReader(f):
            a = abs(float(row["adjustment_deg"]))
            by_size.setdefault(a, []).append(float(row["duration_s"]))
    if not by_size:
        sys.exit(f"{src}: no cycles")
    sizes = sorted(by_size)
    hi = max(max(v) for v in by_size.values())
    width = 0.005
    nbins = int((hi - 0.55) / width) + 2
    bins = [0.55 + i * width for i in range(nbins + 1)]
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(9, 7), gridspec_kw={"height_ratios": [3, 1.3]})
    data = [by_size[s] for s in sizes]
    labels = [f"{s:g} deg" for s in sizes]
    for a in (ax, ax2):
        a.hist(data, bins=bins, stacked=True, label=labels)
        a.axvline(schedule, color="k", ls="--", lw=1)
        for k in range(17, int(hi * 30) + 2):
            a.axvline(k / 30.0, color="0.85", lw=0.5, zorder=0)
        a.set_xlim(0.55, max(hi + 0.05, 0.8))
    ax.set_xlim(0.58, 0.75)
    ax.set_ylabel("cycles")
    ax.set_title("Simulated perception-action cycle durations (cf. paper Fig. 6); grey: multiples of 1/30 s")
    ax.legend(title="adjustment", fontsize=8)
    ax2.set_yscale("log")
    ax2.set_xlabel(f"cycle duration [s]  (dashed: {schedule:g} s schedule)")
    ax2.set_ylabel("cycles (log)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
