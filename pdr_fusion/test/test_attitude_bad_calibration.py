#!/usr/bin/python3
"""rostest: a bad ~calibration_file stops attitude_node at start with a message naming the file."""
import os
import subprocess
import tempfile
import unittest

import rosunit

RUNS = [0]


def run_node(*args):
    # A fresh node name each run: private parameters of an earlier run stay on the server.
    RUNS[0] += 1
    exe = subprocess.check_output(["catkin_find", "pdr_fusion", "attitude_node"], text=True).split()[0]
    return subprocess.run([exe, "__name:=bad_calibration_%d" % RUNS[0]] + list(args),
                          capture_output=True, text=True, timeout=30)


class BadCalibration(unittest.TestCase):
    def check(self, args, *expected):
        r = run_node(*args)
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        for e in expected:
            self.assertIn(e, r.stdout + r.stderr)

    def test_missing_file(self):
        self.check(["_calibration_file:=/nonexistent/calib.yaml"],
                   "~calibration_file: /nonexistent/calib.yaml: cannot open for reading")

    def test_bad_field(self):
        with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
            f.write("accelerometer:\n  scale: [1.0, 2.0]\n  bias: [0, 0, 0]\n"
                    "  nonorthogonality: [0, 0, 0]\n")
        try:
            self.check(["_calibration_file:=" + f.name], f.name, "accelerometer.scale")
        finally:
            os.unlink(f.name)

    def test_both_forms(self):
        self.check(["_calibration_file:=/tmp/x.yaml", "_calibration/accel/scale:=[1.0, 1.0, 1.0]"],
                   "~calibration_file (/tmp/x.yaml) and ~calibration/* are both set")


if __name__ == "__main__":
    rosunit.unitrun("pdr_fusion", "bad_calibration", BadCalibration)
