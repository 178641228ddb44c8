#!/usr/bin/python3
"""Draws the figures of an htamp report from its summary.json (written by `htamp report` / `htamp sweep`):

  success_rate   success rate per group against N (objects) with 95 % Wilson intervals, beside the paper's
                 HTAMP, Ap1 and Ap2 (Akbari, Lagriffoul, Rosell 2019, Table 1)
  planning_time  planning time per group: median with the quartiles as error bars, the runs as dots, the
                 paper's means (Table 1)
  time_split     where the planning time goes (mean per run): task search, reachability, spatial and
                 manipulation reasoning, motion planning and the rest of the planning time, stacked; the
                 paper's Table 2 beside each group

usage: plot_report.py SUMMARY.json OUT_DIR   (writes <name>.png and <name>.svg for each)
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def positions(groups):
    """x of each group: N when the groups have distinct N, else 0, 1, 2 ... with the labels as ticks."""
    ns = [g["objects"] for g in groups]
    if all(n > 0 for n in ns) and len(set(ns)) == len(ns):
        return ns, [str(n) for n in ns], "objects N"
    return list(range(len(groups))), [g["label"] for g in groups], "group"


# Measured series, one per planner (a sweep of several planners has a group per planner and N).
OURS = {"htamp": ("tab:blue", "o"), "ap1": ("black", "v"), "ap2": ("tab:red", "^")}


def by_planner(groups):
    """[(planner, its groups)] in order of first appearance; one series when every group is one planner's."""
    out = {}
    for g in groups:
        out.setdefault(g.get("planner", "htamp"), []).append(g)
    return list(out.items())


def paper_points(groups, key, scale):
    """The paper's value per distinct N among the groups (a multi-planner sweep repeats each N)."""
    seen = {}
    for g in groups:
        if "paper" in g and g["objects"] not in seen:
            seen[g["objects"]] = scale * g["paper"][key]
    return sorted(seen), [seen[n] for n in sorted(seen)]


def save(fig, out_dir, name):
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out_dir, name + "." + ext), dpi=110)
    plt.close(fig)


def success_rate(groups, out_dir, title):
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    series = by_planner(groups)
    for planner, gs in series:
        x, ticks, xlabel = positions(gs)
        color, marker = OURS.get(planner, ("tab:blue", "o"))
        rate = [100 * g["success_rate"] for g in gs]
        low = [100 * (g["success_rate"] - g["wilson_low"]) for g in gs]
        high = [100 * (g["wilson_high"] - g["success_rate"]) for g in gs]
        label = "ours (95 % Wilson)" if len(series) == 1 else planner + " measured (95 % Wilson)"
        ax.errorbar(x, rate, yerr=[low, high], fmt=marker + "-", capsize=4, color=color, label=label)
        for xi, g in zip(x, gs):
            ax.annotate("%d/%d" % (g["successes"], g["runs"]), (xi, 100 * g["success_rate"]),
                        textcoords="offset points", xytext=(6, -12), fontsize=8, color=color)
    for key, name, marker, color in (("success_htamp", "HTAMP (paper)", "s", "tab:green"),
                                     ("success_ap1", "Ap1 (paper)", "v", "tab:gray"),
                                     ("success_ap2", "Ap2 (paper)", "^", "tab:orange")):
        px, py = paper_points(groups, key, 100)
        if px and xlabel == "objects N":
            ax.plot(px, py, marker=marker, linestyle="--", color=color, label=name)
    ax.set_xticks(x)
    ax.set_xticklabels(ticks)
    ax.set_ylim(-5, 105)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("success rate %  (physics verdict)")
    ax.set_title(title + "\nsuccess rate", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=4 if len(series) == 1 else 2,
              frameon=False)
    save(fig, out_dir, "success_rate")


def planning_time(groups, out_dir, title):
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    series = by_planner(groups)
    for planner, gs in series:
        x, ticks, xlabel = positions(gs)
        color, marker = OURS.get(planner, ("tab:blue", "o"))
        med = [g["median_total"] for g in gs]
        low = [g["median_total"] - g["q1_total"] for g in gs]
        high = [g["q3_total"] - g["median_total"] for g in gs]
        spread = (max(x) - min(x)) / 40.0 if len(x) > 1 else 0.05
        if len(x) == 1:
            ax.set_xlim(x[0] - 0.5, x[0] + 0.5)
        for xi, g in zip(x, gs):
            ts = g["t_total"]
            ax.scatter([xi + spread * ((k % 5) - 2) / 2 for k in range(len(ts))], ts, s=8, color=color, alpha=0.3)
        label = "ours: median, quartiles" if len(series) == 1 else planner + " measured: median, quartiles"
        ax.errorbar(x, med, yerr=[low, high], fmt=marker + "-", capsize=4, color=color, label=label)
    for key, name, marker, color in (("time_htamp", "HTAMP mean (paper)", "s", "tab:green"),
                                     ("time_ap1", "Ap1 mean (paper)", "v", "tab:gray"),
                                     ("time_ap2", "Ap2 mean (paper)", "^", "tab:orange")):
        px, py = paper_points(groups, key, 1)
        if px and xlabel == "objects N":
            ax.plot(px, py, marker=marker, linestyle="--", color=color, label=name)
    if min(min(g["t_total"]) for g in groups if g["t_total"]) > 0:
        ax.set_yscale("log")
    ax.set_xticks(x)
    ax.set_xticklabels(ticks)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("planning time per run, s" + (" (log)" if ax.get_yscale() == "log" else ""))
    ax.set_title(title + "\nplanning time (failed runs count with their time)", fontsize=10)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2, frameon=False)
    save(fig, out_dir, "planning_time")


def time_split(groups, out_dir, title):
    has_paper = any("paper" in g for g in groups)
    fig, ax = plt.subplots(figsize=(7.2, 5.0))
    width = 0.38 if has_paper else 0.6
    parts = (("task search", "mean_task", None, "tab:purple"),
             ("reachability", "mean_reachability", "reachability", "tab:blue"),
             ("spatial", "mean_spatial", "spatial", "tab:cyan"),
             ("manipulation", "mean_manipulation", "manipulation", "tab:green"),
             ("other reasoning", None, None, "tab:olive"),
             ("motion planning", "mean_motion", "motion", "tab:red"),
             ("rest (grounding, ...)", None, None, "lightgray"))
    idx = list(range(len(groups)))
    ours_x = [i - width / 2 for i in idx] if has_paper else idx
    bottom = [0.0] * len(groups)
    for name, key, _, color in parts:
        if key is None and name == "other reasoning":
            vals = [max(0.0, g["mean_reasoning"] - g["mean_reachability"] - g["mean_spatial"] - g["mean_manipulation"])
                    for g in groups]
        elif key is None:
            vals = [max(0.0, g["mean_total"] - g["mean_task"] - g["mean_reasoning"] - g["mean_motion"]) for g in groups]
        else:
            vals = [g[key] for g in groups]
        ax.bar(ours_x, vals, width, bottom=bottom, color=color, label=name)
        bottom = [b + v for b, v in zip(bottom, vals)]
    if has_paper:
        pb = [0.0] * len(groups)
        for name, _, pkey, color in parts:
            if pkey is None:
                continue
            vals = [g["paper"][pkey] if "paper" in g else 0.0 for g in groups]
            ax.bar([i + width / 2 for i in idx], vals, width, bottom=pb, color=color, alpha=0.45, hatch="//",
                   edgecolor="white")
            pb = [b + v for b, v in zip(pb, vals)]
        ax.bar([0], [0], color="white", hatch="//", edgecolor="gray", label="paper (Table 2), hatched")
    if len(groups) == 1:
        ax.set_xlim(-1, 1)
    ax.set_xticks(idx)
    ax.set_xticklabels([g["label"] for g in groups], rotation=20, fontsize=8)
    ax.set_ylabel("mean time per run, s")
    ax.set_title(title + "\nwhere the planning time goes" + (" (left ours, right the paper's)" if has_paper else ""),
                 fontsize=10)
    ax.grid(alpha=0.3, axis="y")
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=4, frameon=False)
    save(fig, out_dir, "time_split")


def main():
    if len(sys.argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    with open(sys.argv[1]) as f:
        summary = json.load(f)
    groups = summary["groups"]
    if not groups:
        return 1
    title = summary.get("title", "htamp")
    if len(title) > 70:
        title = title[:70] + "…"
    success_rate(groups, sys.argv[2], title)
    planning_time(groups, sys.argv[2], title)
    time_split(groups, sys.argv[2], title)
    return 0


if __name__ == "__main__":
    sys.exit(main())
