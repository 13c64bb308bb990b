#!/usr/bin/env python3
"""Errors of pdr_offline runs at surveyed points, pooled over walks.

usage: score_surveyed_walks.py DATASET RUNS
  DATASET  a site-1 style folder: DATASET/traces/<id>.waypoints.csv (t, x, y)
  RUNS     one pdr_offline --out folder per walk: RUNS/<id>/poses.csv

The estimate (poses.csv, linear between its rows, held at its ends) at the times of every
surveyed point after the first, as the tests' evaluateTrace scores the filter. Prints the
walks, the points, and the median and 90th percentile of the errors [m]. Exit 1 on a missing
or malformed file (named).
"""
import csv
import math
import os
import sys


def rows(path, columns):
    try:
        with open(path, newline="") as f:
            table = list(csv.DictReader(f))
        return [[float(r[c]) for c in columns] for r in table]
    except (OSError, KeyError, ValueError, TypeError) as e:
        sys.exit(f"score_surveyed_walks: {path}: {e!r}")


def at(poses, t):
    if t <= poses[0][0]:
        return poses[0][1:3]
    for (t0, x0, y0), (t1, x1, y1) in zip(poses, poses[1:]):
        if t <= t1:
            a = (t - t0) / (t1 - t0) if t1 > t0 else 1.0
            return x0 + a * (x1 - x0), y0 + a * (y1 - y0)
    return poses[-1][1:3]


def percentile(v, q):
    pos = q * (len(v) - 1)
    lo = int(math.floor(pos))
    hi = min(lo + 1, len(v) - 1)
    return v[lo] + (pos - lo) * (v[hi] - v[lo])


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__.strip().splitlines()[2])
    dataset, runs = sys.argv[1:]
    errors, walks = [], sorted(os.listdir(runs))
    for walk in walks:
        poses = rows(os.path.join(runs, walk, "poses.csv"), ["t", "x", "y"])
        points = rows(os.path.join(dataset, "traces", walk + ".waypoints.csv"), ["t", "x", "y"])
        for t, x, y in points[1:]:
            px, py = at(poses, t)
            errors.append(math.hypot(px - x, py - y))
    if not errors:
        sys.exit(f"score_surveyed_walks: {runs}: no walk with a surveyed point after the first")
    errors.sort()
    print(f"{len(walks)} walks, {len(errors)} surveyed points: median {percentile(errors, 0.5):.2f} m"
          f" p90 {percentile(errors, 0.9):.2f} m")


if __name__ == "__main__":
    main()
