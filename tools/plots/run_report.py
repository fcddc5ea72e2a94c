#!/usr/bin/python3
"""Report of one deployment run (tools/demo.sh): PNG figures and a summary.

Inputs, written by the C++ processes:
  --frames   the scheduler's frame log (scheduler --csv): one row per frame, the
             column `tasks` is "task:cycles:realised:condition:weight:utility;..."
             (names %XX-escaped; utility U(0)/U(1)/... as planned)
  --record   a `verge record` folder: grants.csv, outcomes.csv, telemetry.csv

Outputs in --out:
  allocation.png  cycles granted per task in every scheduling frame (stacked)
  outcomes.png    grants, successes and failures per task
  vergence.png    the vergence task's telemetry: p (px) and total vergence (deg) over time
  why.txt         per frame and task: cycles k of K, the gain w (U(k) - U(k-1)) of
                  its last cycle and the gain w (U(k+1) - U(k)) one more would bring
and --summary: a per-task table and why each task got its cycles in the last
frame (also printed when --summary is not given).

  /usr/bin/python3 tools/plots/run_report.py --frames out/demo/frames.csv --record out/demo/record --out out/demo
"""
import argparse
import collections
import csv
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def unescape(s):
    return re.sub(r"%([0-9A-Fa-f]{2})", lambda m: chr(int(m.group(1), 16)), s)


def read_csv(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def read_frames(path):
    """[(frame, {task: cycles}, {task: (weight, [U(0), U(1), ...], condition)})] from the frame log."""
    frames = []
    for row in read_csv(path):
        alloc, plans = {}, {}
        for item in filter(None, row.get("tasks", "").split(";")):
            parts = item.split(":")
            if len(parts) >= 2:
                alloc[unescape(parts[0])] = alloc.get(unescape(parts[0]), 0) + int(parts[1])
            if len(parts) >= 6 and parts[5]:
                plans[unescape(parts[0])] = (float(parts[4]), [float(u) for u in parts[5].split("/")], unescape(parts[3]))
        frames.append((int(row["frame"]), alloc, plans))
    return frames


def gains(k, weight, curve):
    """(gain of the last cycle granted, gain of one more): w (U(k) - U(k-1)), w (U(k+1) - U(k)); None past 0 or K."""
    last = weight * (curve[k] - curve[k - 1]) if 0 < k < len(curve) else None
    more = weight * (curve[k + 1] - curve[k]) if 0 <= k < len(curve) - 1 else None
    return last, more


def fmt_gain(g):
    return "-" if g is None else f"{g:+.4f}"


def explain(frames):
    """why.txt lines for every frame, and the summary's lines for the last frame with plans."""
    rows = [f"{'frame':>5} {'task':<14}{'k/K':>7} {'w':>5} {'w U(k)':>8} {'last cycle':>11} {'one more':>9}  condition"]
    last_lines = []
    for frame, alloc, plans in frames:
        for t, (w, curve, cond) in sorted(plans.items()):
            k = alloc.get(t, 0)
            last, more = gains(k, w, curve)
            rows.append(f"{frame:>5} {t:<14}{f'{k}/{len(curve) - 1}':>7} {w:>5.2f} {w * curve[min(k, len(curve) - 1)]:>8.4f} "
                        f"{fmt_gain(last):>11} {fmt_gain(more):>9}  {cond or '(overall)'}")
        if plans:
            last_lines = [f"why (frame {frame}): a cycle goes where it gains most; each task's last cycle against one more:"]
            for t, (w, curve, cond) in sorted(plans.items()):
                k = alloc.get(t, 0)
                last, more = gains(k, w, curve)
                last_lines.append(f"  {t:<12} k = {k} of {len(curve) - 1}: last cycle {fmt_gain(last)}, one more {fmt_gain(more)}"
                                  f"  (w = {w:g}, U = {' '.join(f'{u:.3f}' for u in curve)}; {cond or 'overall profile'})")
    return rows, last_lines


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--frames", required=True, help="scheduler frame log (CSV)")
    ap.add_argument("--record", required=True, help="verge record folder")
    ap.add_argument("--out", required=True, help="folder for the PNG figures")
    ap.add_argument("--summary", help="write the summary table here")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)

    frames = read_frames(a.frames)
    grants = read_csv(os.path.join(a.record, "grants.csv"))
    outcomes = read_csv(os.path.join(a.record, "outcomes.csv"))
    telemetry = read_csv(os.path.join(a.record, "telemetry.csv"))
    tasks = sorted({t for _, al, _ in frames for t in al} | {g["task"] for g in grants} | {o["task"] for o in outcomes})

    # allocation over time
    fig, ax = plt.subplots(figsize=(9, 4))
    xs = [f for f, _, _ in frames]
    bottom = [0] * len(frames)
    for t in tasks:
        ys = [al.get(t, 0) for _, al, _ in frames]
        ax.bar(xs, ys, bottom=bottom, label=t)
        bottom = [b + y for b, y in zip(bottom, ys)]
    ax.set_xlabel("scheduling frame")
    ax.set_ylabel("cycles granted")
    ax.set_title("Allocation of the cycles of each frame")
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "allocation.png"), dpi=110)
    plt.close(fig)

    # outcomes per task
    n_grants = collections.Counter(g["task"] for g in grants if g["revision"] == "0")
    succ = collections.Counter(o["task"] for o in outcomes if o["success"] == "1")
    fail = collections.Counter(o["task"] for o in outcomes if o["success"] != "1")
    fig, ax = plt.subplots(figsize=(7, 4))
    idx = range(len(tasks))
    w = 0.27
    ax.bar([i - w for i in idx], [n_grants[t] for t in tasks], w, label="grants", color="0.6")
    ax.bar([i for i in idx], [succ[t] for t in tasks], w, label="successes", color="tab:green")
    ax.bar([i + w for i in idx], [fail[t] for t in tasks], w, label="failures", color="tab:red")
    ax.set_xticks(list(idx))
    ax.set_xticklabels(tasks)
    ax.set_ylabel("count")
    ax.set_title("Grants and outcomes per task")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "outcomes.png"), dpi=110)
    plt.close(fig)

    # vergence trajectories
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    t0 = min((float(r["t_unix_s"]) for r in telemetry), default=0.0)
    by_grant = collections.OrderedDict()
    for r in telemetry:
        by_grant.setdefault((r["task"], r["epoch"], r["seq"]), []).append(r)
    for rows in by_grant.values():
        rows.sort(key=lambda r: int(r["cycle_index"]))
        ts = [float(r["t_unix_s"]) - t0 for r in rows]
        ax1.plot(ts, [float(r["p_px"]) for r in rows], ".-", lw=1, ms=3)
        ax2.plot(ts, [float(r["vergence_deg"]) for r in rows], ".-", lw=1, ms=3)
    ax1.axhline(0, color="k", lw=0.5)
    ax1.set_ylabel("p (px): vergence error")
    ax1.set_title("Vergence trajectories (one line per grant)")
    ax2.set_ylabel("total vergence (deg)")
    ax2.set_xlabel("wall time (s)")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "vergence.png"), dpi=110)
    plt.close(fig)

    # summary
    cycles = collections.Counter()
    served = collections.Counter()
    for _, al, _ in frames:
        for t, c in al.items():
            cycles[t] += c
            served[t] += 1 if c > 0 else 0
    lines = [f"[demo] {len(frames)} frames, {len(grants)} grant samples, {len(outcomes)} outcomes, "
             f"{len(telemetry)} telemetry samples",
             f"{'task':<14}{'frames':>7}{'cycles':>8}{'grants':>8}{'outcomes':>9}{'success':>9}{'mean |p|':>10}"]
    for t in tasks:
        outs = [o for o in outcomes if o["task"] == t]
        n = len(outs)
        mean_p = sum(abs(float(o["final_p_px"])) for o in outs) / n if n else float("nan")
        rate = f"{100.0 * succ[t] / n:.0f}%" if n else "-"
        lines.append(f"{t:<14}{served[t]:>7}{cycles[t]:>8}{n_grants[t]:>8}{n:>9}{rate:>9}{mean_p:>10.2f}")
    why_rows, why_last = explain(frames)
    with open(os.path.join(a.out, "why.txt"), "w") as f:
        f.write("\n".join(why_rows) + "\n")
    lines.extend(why_last)
    lines.append(f"figures: {', '.join(os.path.join(a.out, n) for n in ('allocation.png', 'outcomes.png', 'vergence.png'))}"
                 f"; per frame: {os.path.join(a.out, 'why.txt')}")
    text = "\n".join(lines) + "\n"
    if a.summary:
        with open(a.summary, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
