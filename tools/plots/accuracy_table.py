#!/usr/bin/env python3
"""Per-budget accuracy tables from one or more `verge evaluate` trials.csv files.

    tools/plots/accuracy_table.py out/evaluate/trials.csv [more.csv=label ...] [--md OUT.md] [--png OUT.png]

For every policy and budget k: the median |true vergence error| (deg) with a
distribution-free 95 % interval (order statistics of the binomial: ranks
n/2 -+ 1.96 sqrt(n)/2), and r with its Wilson interval. Then, for the
specialised policy against every baseline on the same trials (same trial
index and budget: every policy but shortcut-5 runs on the same worlds), the
paired comparison: the difference of the medians, the trials on which the
specialised policy is closer / farther, the two-sided sign-test p-value and
its verdict (better / worse: significantly more trials closer / farther).
A label after '=' suffixes the Q-table policies of that file (to compare two
Q-tables evaluated on the same trials). --png draws the medians with their
intervals against k for every specialised policy and the hand-made baselines
(theta-m, theta-s, pd), log scale; written atomically.
"""
import csv
import math
import sys

BASELINES = ["iterated-1", "theta-m", "theta-s", "pd"]


def median_ci(values):
    v = sorted(values)
    n = len(v)
    if n == 0:
        return math.nan, math.nan, math.nan
    m = (v[(n - 1) // 2] + v[n // 2]) / 2
    h = 1.96 * math.sqrt(n) / 2
    lo = max(0, int(math.floor(n / 2 - h)) - 1)
    hi = min(n - 1, int(math.ceil(n / 2 + h)))
    return m, v[lo], v[hi]


def wilson(s, n, z=1.96):
    if n == 0:
        return math.nan, math.nan, math.nan
    p = s / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    w = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return p, c - w, c + w


def sign_test_p(wins, losses):
    """Two-sided exact binomial sign test (ties dropped)."""
    n = wins + losses
    if n == 0:
        return 1.0
    k = min(wins, losses)
    # P(X <= k) for X ~ Bin(n, 1/2), in logs to stay finite for large n.
    logs = [math.lgamma(n + 1) - math.lgamma(i + 1) - math.lgamma(n - i + 1) - n * math.log(2) for i in range(k + 1)]
    mx = max(logs)
    tail = math.exp(mx) * sum(math.exp(x - mx) for x in logs)
    return min(1.0, 2 * tail)


def plot_medians(path, order, ks, rows, err):
    """Median |true error| with its 95 % interval against k, one line per policy."""
    import os
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    shown = [p for p in order if p.startswith("specialised") or p in ("theta-m", "theta-s", "pd")]
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    for i, p in enumerate(shown):
        pts = []
        for k in ks:
            e = [x for x in (err(r) for r in rows.get((p, k), {}).values()) if x is not None]
            if e:
                pts.append((k, *median_ci(e)))
        if not pts:
            continue
        off = (i - (len(shown) - 1) / 2) * 0.04  # keep the intervals apart
        x = [k + off for k, *_ in pts]
        m = [v[1] for v in pts]
        lo = [v[1] - v[2] for v in pts]
        hi = [v[3] - v[1] for v in pts]
        style = "--" if not p.startswith("specialised") else "-"
        ax.errorbar(x, m, yerr=[lo, hi], fmt="o" + style, capsize=3, markersize=4, linewidth=1.2, label=p)
    ax.set_yscale("log")
    ax.set_xticks(ks)
    ax.set_xlabel("budget k (perception-action cycles)")
    ax.set_ylabel("median |true vergence error| (deg), 95 % interval")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, path)


def main(argv):
    md_out = None
    png_out = None
    for flag in ("--md", "--png"):
        if flag in argv:
            i = argv.index(flag)
            if i + 1 >= len(argv):
                sys.exit(f"accuracy_table: {flag} needs a file name")
            if flag == "--md":
                md_out = argv[i + 1]
            else:
                png_out = argv[i + 1]
            del argv[i:i + 2]
    if not argv:
        sys.exit(__doc__)
    rows = {}  # (policy, k) -> {trial: row}
    order = []
    for spec in argv:
        path, label = (spec.split("=", 1) + [""])[:2]
        try:
            reader = csv.DictReader(open(path))
        except OSError as e:
            print(f"accuracy_table: {path}: {e.strerror}", file=sys.stderr)
            sys.exit(2)
        if "policy" not in (reader.fieldnames or []) or "true_error_deg" not in reader.fieldnames:
            print(f"accuracy_table: {path}: not a trials.csv of verge evaluate (no policy/true_error_deg column)",
                  file=sys.stderr)
            sys.exit(2)
        for r in reader:
            pol = r["policy"]
            if label and pol in ("specialised", "iterated-1", "shortcut-5"):
                pol = f"{pol}/{label}"
            if pol not in order:
                order.append(pol)
            cell = rows.setdefault((pol, int(r["budget"])), {})
            cell[r.get("trial") or f"row{len(cell)}"] = r  # older files have no trial column: not paired
    ks = sorted({k for (_, k) in rows})
    out = []

    def err(r):
        e = r["true_error_deg"]
        return None if e in ("nan", "") else abs(float(e))

    def median_cell(t):
        e = [x for x in (err(r) for r in t) if x is not None]
        m, lo, hi = median_ci(e)
        return "-" if not e else f"{m:.3f} [{lo:.3f}, {hi:.3f}] ({len(e)})"

    def r_cell(t):
        r, lo, hi = wilson(sum(int(x["success"]) for x in t), len(t))
        return "-" if not t else f"{r:.3f} [{lo:.3f}, {hi:.3f}]"

    for title, cell in (("Median |true error| (deg) [95 % interval], n per cell:", median_cell),
                        ("Success rate r [95 % Wilson interval]:", r_cell)):
        out.append(("\n" if out else "") + title + "\n")
        out.append("| policy | " + " | ".join(f"k={k}" for k in ks) + " |")
        out.append("|---|" + "---|" * len(ks))
        for p in order:
            out.append(f"| {p} | " + " | ".join(cell(list(rows.get((p, k), {}).values())) for k in ks) + " |")
    for spec_pol in [p for p in order if p.startswith("specialised")]:
        suffix = spec_pol[len("specialised"):]
        bases = [b + suffix if b == "iterated-1" else b for b in BASELINES]
        out.append(f"\nPaired, {spec_pol} against each baseline on the same trials: median difference (deg, "
                   "negative = specialised better), closer/farther trials, sign-test p:\n")
        out.append("| baseline | " + " | ".join(f"k={k}" for k in ks) + " |")
        out.append("|---|" + "---|" * len(ks))
        for b in bases:
            if b not in order:
                continue
            cells = []
            for k in ks:
                a, c = rows.get((spec_pol, k), {}), rows.get((b, k), {})
                common = [t for t in a if t in c and err(a[t]) is not None and err(c[t]) is not None]
                if not common:
                    cells.append("-")
                    continue
                ea = [err(a[t]) for t in common]
                eb = [err(c[t]) for t in common]
                wins = sum(x < y for x, y in zip(ea, eb))
                losses = sum(x > y for x, y in zip(ea, eb))
                d = median_ci(ea)[0] - median_ci(eb)[0]
                pv = sign_test_p(wins, losses)
                # The verdict is the sign test's: more trials closer (better) or farther (worse), at 5 %.
                verdict = "better" if (wins > losses and pv < 0.05) else "worse" if (losses > wins and pv < 0.05) else "n.s."
                cells.append(f"{d:+.3f}, {wins}/{losses}, p={pv:.2g} ({verdict})")
            out.append(f"| {b} | " + " | ".join(cells) + " |")
    text = "\n".join(out) + "\n"
    print(text, end="")
    if md_out:
        tmp = md_out + ".tmp"
        with open(tmp, "w") as f:
            f.write(text)
        import os
        os.replace(tmp, md_out)
    if png_out:
        plot_medians(png_out, order, ks, rows, err)


if __name__ == "__main__":
    main(sys.argv[1:])
