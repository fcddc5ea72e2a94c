#!/usr/bin/env python3
"""Figures of the reproduction report (paper Figures 6 to 11) from the CSV
files that `verge train` and `verge evaluate` write. Called by `verge report`.

usage: report.py RUN_DIR OUT_DIR
RUN_DIR holds learning_curve.csv, policy.csv (from train) and trials.csv,
cycles.csv, summary.csv (from evaluate); missing inputs skip their figures.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read(path):
    if not os.path.exists(path):
        return None
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def save(fig, out_dir, name):
    path = os.path.join(out_dir, name)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print(path)


def specialised(trials, flag):
    """The trials of the specialised policies whose `flag` column is "1"."""
    return [r for r in trials or [] if r["policy"] == "specialised" and r[flag] == "1"]


def label_and_save(fig, ax, xlabel, ylabel, title, out_dir, name):
    """One-axes figures: labels, title and legend, then save()."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(fontsize=8)
    save(fig, out_dir, name)


def label_panels_and_save(fig, axes, ylabel, suptitle, out_dir, name, legend=False):
    """Figures of panels side by side: the first panel's y label (and legend),
    the figure's title, then save()."""
    axes[0].set_ylabel(ylabel)
    if legend:
        axes[0].legend(fontsize=8)
    fig.suptitle(suptitle)
    save(fig, out_dir, name)


def fig6_cycle_durations(cycles, out_dir):
    if not cycles:
        return
    by_action = {}
    for r in cycles:
        if r.get("dropped") == "1" or not r.get("duration_s"):
            continue
        by_action.setdefault(float(r["action_deg"]), []).append(float(r["duration_s"]))
    if not by_action:
        return
    fig, ax = plt.subplots(figsize=(7, 4))
    bins = np.arange(0.55, 1.85, 1.0 / 90.0)
    actions = sorted(by_action)
    ax.hist([by_action[a] for a in actions], bins=bins, stacked=True,
            label=[f"{a:g} deg" for a in actions])
    ax.axvline(0.7, color="k", ls="--", lw=1, label="0.7 s schedule")
    label_and_save(fig, ax, "cycle duration (s)", "cycles", "Fig. 6: perception-action cycle durations by adjustment",
                   out_dir, "fig6_cycle_durations.png")


def fig7_learning_curves(curve, out_dir):
    if not curve:
        return
    fig, ax = plt.subplots(figsize=(7, 4))
    lengths = sorted({int(r["length"]) for r in curve})
    for L in lengths:
        rows = [r for r in curve if int(r["length"]) == L]
        x = [int(r["trial"]) for r in rows]
        y = [float(r["mean_reward_100"]) for r in rows]
        style = "-" if L in (1, max(lengths)) else ":"
        ax.plot(x, y, style, lw=1.2, label=f"length {L}")
    label_and_save(fig, ax, "training trial", "mean reward -|p| (px), last 100 of that length", "Fig. 7: learning curves",
                   out_dir, "fig7_learning_curves.png")


def fig8_p_by_neighbour(trials, out_dir):
    rows = specialised(trials, "final_valid")
    if not rows:
        return
    nb = [int(r["final_p_col"]) for r in rows if r["success"] == "1"]
    nn = [int(r["final_p_col"]) for r in rows if r["success"] == "0"]
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.5), sharex=True)
    lim = 9
    bins = np.arange(-lim - 0.5, lim + 1.5, 1)
    for ax, data, title in ((axes[0], nb, "p, p' neighbours"), (axes[1], nn, "not neighbours")):
        ax.hist(np.clip(data, -lim, lim), bins=bins, color="tab:blue" if ax is axes[0] else "tab:red")
        ax.set_title(f"{title} (n={len(data)})")
        ax.set_xlabel("final best column p")
    label_panels_and_save(fig, axes, "trials", "Fig. 8: final p by neighbour bit (specialised policies)", out_dir,
                          "fig8_p_by_neighbour.png")


def fig9_accuracy(trials, out_dir):
    rows = specialised(trials, "success")
    if not rows:
        return
    ks = sorted({int(r["budget"]) for r in rows})
    fig, axes = plt.subplots(1, len(ks), figsize=(2.4 * len(ks), 3), sharey=True)
    axes = np.atleast_1d(axes)
    bins = np.arange(-6.25, 6.5, 0.5)
    for ax, k in zip(axes, ks):
        p = [float(r["final_p_px"]) for r in rows if int(r["budget"]) == k]
        ax.hist(np.clip(p, -6, 6), bins=bins, density=True)
        ax.set_title(f"k = {k}")
        ax.set_xlabel("final p (px)")
    label_panels_and_save(fig, axes, "density", "Fig. 9: accuracy given success, specialised length-k policies", out_dir,
                          "fig9_accuracy.png")


def fig10_performance(summary, out_dir):
    if not summary:
        return
    policies = []
    for r in summary:
        if r["policy"] not in policies:
            policies.append(r["policy"])
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for pol in policies:
        rows = sorted((r for r in summary if r["policy"] == pol), key=lambda r: int(r["k"]))
        k = np.array([int(r["k"]) for r in rows])
        r_ = np.array([float(r["r"]) for r in rows])
        lo = np.array([float(r["r_low"]) for r in rows])
        hi = np.array([float(r["r_high"]) for r in rows])
        s = np.array([float(r["sigma_c"]) for r in rows])
        slo = np.array([float(r["sigma_c_low"]) for r in rows])
        shi = np.array([float(r["sigma_c_high"]) for r in rows])
        lw = 2.5 if pol == "specialised" else 1.2
        axes[0].errorbar(k, r_, yerr=[r_ - lo, hi - r_], marker="o", lw=lw, capsize=3, label=pol)
        axes[1].errorbar(k, s, yerr=[s - slo, shi - s], marker="o", lw=lw, capsize=3, label=pol)
    axes[0].set_ylabel("success rate r (95 % CI)")
    axes[1].set_ylabel("sigma_c (px, 95 % CI)")
    for ax in axes:
        ax.set_xlabel("perception-action cycles")
        ax.set_xticks(range(1, 1 + max(int(r["k"]) for r in summary)))
    axes[0].legend(fontsize=8)
    fig.suptitle("Fig. 10: performance of all policies")
    save(fig, out_dir, "fig10_performance.png")


def fig11_policy(policy, out_dir):
    if not policy:
        return
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, nb in zip(axes, ("0", "1")):
        rows = [r for r in policy if r["neighbours"] == nb]
        for s_r in sorted({int(r["s_r"]) for r in rows}):
            pr = sorted((r for r in rows if int(r["s_r"]) == s_r), key=lambda r: float(r["p_mid_px"]))
            ax.plot([float(r["p_mid_px"]) for r in pr], [float(r["action_deg"]) for r in pr],
                    marker="o", label=f"{s_r + 1} cycles left")
        ax.set_title("p, p' neighbours" if nb == "1" else "not neighbours")
        ax.set_xlabel("|p| (px, bin centre)")
        ax.set_yscale("log")
    label_panels_and_save(fig, axes, "greedy adjustment (deg)", "Fig. 11: learned policy surfaces Theta_f(p, p', s_r)",
                          out_dir, "fig11_policy.png", legend=True)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    run, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    fig6_cycle_durations(read(os.path.join(run, "cycles.csv")), out)
    fig7_learning_curves(read(os.path.join(run, "learning_curve.csv")), out)
    trials = read(os.path.join(run, "trials.csv"))
    fig8_p_by_neighbour(trials, out)
    fig9_accuracy(trials, out)
    fig10_performance(read(os.path.join(run, "summary.csv")), out)
    fig11_policy(read(os.path.join(run, "policy.csv")), out)


if __name__ == "__main__":
    main()
