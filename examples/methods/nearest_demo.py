#!/usr/bin/env python3
"""Nearest demonstration: a minimal external generalisation method for furrow.

furrow runs an external method as

    COMMAND... REQUEST.json PLAN.csv

in a fresh temporary folder. REQUEST.json names the task, the new target, the task's segments,
the demonstrations the method may use (their CSV files and targets), the required time step and
the joint names; the method writes its plan to PLAN.csv, either in Cartesian space
(t,x,y,z,qw,qx,qy,qz,segment) or in joint space (t,<joint names>,segment), and exits 0.
See docs/methods.md for the whole protocol.

This method does not generalise at all: it replays, in joint space, the demonstration whose
target is nearest to the new one (the first listed on a tie). It is the baseline any real method
should beat, and a template to start from. Python 3 standard library only.
"""

import csv
import json
import math
import sys


def main(request_path, plan_path):
    with open(request_path, encoding="utf-8") as f:
        request = json.load(f)
    target = request["target"]
    # min() keeps the first of equally near demonstrations
    demo = min(request["demos"], key=lambda d: math.dist(d["target"], target))

    with open(demo["joints_csv"], newline="", encoding="utf-8") as f:
        rows = [[cell.strip() for cell in row] for row in csv.reader(f) if any(c.strip() for c in row)]
    header, samples = rows[0], rows[1:]
    # columns by name, in the order the plan's header needs (t first, then request's joints)
    columns = [header.index(name) for name in ["t"] + request["joint_names"]]
    segment_end = demo["segment_end"]

    with open(plan_path, "w", newline="", encoding="utf-8") as f:
        out = csv.writer(f, lineterminator="\n")
        out.writerow(["t"] + request["joint_names"] + ["segment"])
        segment = 0
        for k, row in enumerate(samples):
            # sample k belongs to the first segment s with k <= segment_end[s]
            while segment < len(segment_end) - 1 and k > segment_end[segment]:
                segment += 1
            # the cells are copied as text, so every number is exactly the demonstration's
            out.writerow([row[c] for c in columns] + [segment])


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: nearest_demo.py REQUEST.json PLAN.csv")
    main(sys.argv[1], sys.argv[2])
