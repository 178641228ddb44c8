#!/usr/bin/env python3
"""How often a sweep's plans pick objects: picks, distinct objects picked, and plans that pick one object twice.

    tools/plan_picks.py DIR/plans [DIR/plans ...]

Reads the htamp-plan v1 files a sweep writes (`DIR/plans/<label>-scene<S>-seed<P>.json`) and prints one line
per label: the plans, the mean number of pick actions, the mean number of distinct objects picked, and how
many plans pick some object more than once (the paper says Ap1 may move objects more than once).
"""
import json
import os
import re
import sys
from collections import defaultdict


def picks(plan):
    """The plan's pick actions in order; the steps of one action share its action_index and name."""
    actions = []
    for step in plan["steps"]:
        key = (step.get("action_index"), step.get("action"))
        if key[1] and (not actions or actions[-1] != key):
            actions.append(key)
    return [name.split()[2] for _, name in actions if name.startswith("(pickup")]


def main(dirs):
    per_label = defaultdict(list)
    for d in dirs:
        for f in sorted(os.listdir(d)):
            m = re.match(r"(.+)-scene\d+-seed\d+(-repeat\d+)?\.json$", f)
            if not m:
                continue
            with open(os.path.join(d, f)) as fh:
                objects = picks(json.load(fh))
            twice = any(objects.count(o) > 1 for o in set(objects))
            per_label[m.group(1)].append((len(objects), len(set(objects)), twice))
    for label, rows in per_label.items():
        n = len(rows)
        print("%s: %d plans, %.1f picks, %.1f distinct objects, %d plans pick an object twice" %
              (label, n, sum(r[0] for r in rows) / n, sum(r[1] for r in rows) / n, sum(r[2] for r in rows)))
    return 0


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1:]))
