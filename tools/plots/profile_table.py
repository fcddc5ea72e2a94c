#!/usr/bin/env python3
"""What a profiles file says per budget, as the scheduler reads it.

    tools/plots/profile_table.py deploy/profiles/vergence_default.yaml [--policy specialised] [--condition ""]
                                 [--scale-cols 1]

For every budget k of the chosen profile: r, the share of the successes whose
final p lies within 1 px and 3 px or more (from the accuracy histogram, whose
bins are hist_bin_cols columns of column_px pixels), and the expected utility
under `utility: accuracy`, U(k) = r(k) E[1 / (1 + |p| / c) | success] with
c = --scale-cols columns (docs/SCHEDULER.md, "Utility"; U(0) = 0). It reads
the file only (the checksum line is skipped, not verified: `verge` checks it).
"""
import argparse
import sys

import yaml


def load(path):
    with open(path) as f:
        text = f.read()
    body = text.split("\ncrc32:")[0]
    return yaml.safe_load(body)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("profiles")
    ap.add_argument("--policy", default="specialised")
    ap.add_argument("--condition", default="")
    ap.add_argument("--scale-cols", type=float, default=1.0)
    a = ap.parse_args()
    try:
        doc = load(a.profiles)
        chosen = [p for p in doc["profiles"] if p["policy"] == a.policy and p.get("condition", "") == a.condition]
    except (OSError, yaml.YAMLError, KeyError, TypeError) as e:
        sys.exit(f"{a.profiles}: not a readable profiles file ({e})")
    if not chosen:
        sys.exit(f"{a.profiles}: no profile with policy '{a.policy}' and condition '{a.condition}'")
    p = chosen[0]
    column_px = float(p.get("column_px", 8.0))
    print(f"{a.profiles}: policy {a.policy}, condition '{a.condition}', column {column_px:g} px")
    print("| k | r | within 1 px | 3 px or more | U(k), accuracy |")
    print("|---|---|---|---|---|")
    print("| 0 | - | - | - | 0.000 |")
    for b in p["budgets"]:
        hist = b.get("hist", [])
        if "hist_min_col" in b:
            first, bin_cols = b["hist_min_col"], 1.0
        else:
            first, bin_cols = b.get("hist_min_bin", 0), float(b.get("hist_bin_cols", 1.0))
        total = sum(hist)
        r = float(b["r"])
        if total == 0:
            print(f"| {b['k']} | {r:.3f} | - | - | - |")
            continue
        px = [abs((first + i) * bin_cols * column_px) for i in range(len(hist))]
        within1 = sum(n for n, x in zip(hist, px) if x <= 1.0) / total
        over3 = sum(n for n, x in zip(hist, px) if x >= 3.0) / total
        score = sum(n / (1 + x / column_px / a.scale_cols) for n, x in zip(hist, px)) / total
        print(f"| {b['k']} | {r:.3f} | {within1:.2f} | {over3:.2f} | {r * score:.3f} |")


if __name__ == "__main__":
    main()
