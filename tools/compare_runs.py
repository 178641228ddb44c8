#!/usr/bin/env python3
"""Compare two sweeps' runs.csv row by row: the same (label, scene, seed, planner) must have the same outcome.

    tools/compare_runs.py A/runs.csv B/runs.csv [--labels clutter-15,clutter-20]

Compared: what decides an answer (outcome, plan, counters) and the monitored outcome where both files have it;
times are left out. Prints the rows that differ and exits 1 if any does, except rows that are time-outs in both
(their counters depend on where the clock stopped the search), which are listed apart.
"""
import argparse
import csv
import sys

FIELDS = ["planner", "physics", "success", "plan_length", "plan_hash", "trials", "evaluated", "motion_calls",
          "learned_facts"]
MONITORED = ["monitored_physics", "monitored_success"]


def read(path, labels):
    with open(path, newline="") as f:
        rows = {}
        for r in csv.DictReader(f):
            if labels and r["label"] not in labels:
                continue
            rows[(r["label"], r["scene_seed"], r["planner_seed"], r.get("planner_name", ""))] = r
        return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--labels", default="", help="comma-separated group labels (default: all)")
    args = ap.parse_args()
    labels = set(filter(None, args.labels.split(",")))
    a, b = read(args.a, labels), read(args.b, labels)
    fields = FIELDS + [m for m in MONITORED if any(m in r for r in a.values()) and any(m in r for r in b.values())]
    differ, timeouts = [], []
    for key in sorted(set(a) | set(b)):
        ra, rb = a.get(key), b.get(key)
        if ra is not None and rb is not None and all(ra.get(f) == rb.get(f) for f in fields):
            continue
        both_timeout = ra and rb and ra["planner"] == rb["planner"] == "timeout" and ra["success"] == rb["success"]
        (timeouts if both_timeout else differ).append(key)
    print(f"{len(a)} and {len(b)} rows; compared {', '.join(fields)}")
    print(f"differing: {len(differ)}; time-outs in both with other counters: {len(timeouts)}")
    for key in differ:
        print("  differs:", "/".join(key))
    for key in timeouts:
        print("  time-out in both:", "/".join(key))
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
