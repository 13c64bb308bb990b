#!/usr/bin/python3
"""An independent reader of pdr_calibrate's YAML (no code shared with the suite).

Applies u = T^-1 K^-1 (y - b) to the mean raw sample of every interval the file lists and prints
the RMS of |u| - reference over them, i.e. the accelerometer's residual_rms_after recomputed.
usage: apply_calibration.py CALIB.yaml IMU_TK_RECORDING
"""
import math
import sys

import yaml


def correct(section, y):
    k = section["scale"]
    b = section["bias"]
    ax, ay, az = section["nonorthogonality"]
    # v = K^-1 (y - b); then solve T u = v with T = [[1,0,0],[az,1,0],[-ay,ax,1]] (lower triangular).
    v = [(y[i] - b[i]) / k[i] for i in range(3)]
    u0 = v[0]
    u1 = v[1] - az * u0
    u2 = v[2] + ay * u0 - ax * u1
    return (u0, u1, u2)


def main():
    calib_path, recording = sys.argv[1], sys.argv[2]
    with open(calib_path) as f:
        section = yaml.safe_load(f)["accelerometer"]
    rows = []
    with open(recording) as f:
        for line in f:
            line = line.strip()
            if line and not line.startswith("#"):
                rows.append([float(x) for x in line.split()[:4]])
    squares = []
    for t0, t1 in section["intervals"]:
        inside = [r for r in rows if t0 <= r[0] <= t1]
        mean = [sum(r[i + 1] for r in inside) / len(inside) for i in range(3)]
        u = correct(section, mean)
        squares.append((math.sqrt(sum(x * x for x in u)) - section["reference"]) ** 2)
    print("intervals %d rms %.9g" % (len(squares), math.sqrt(sum(squares) / len(squares))))


if __name__ == "__main__":
    main()
