#!/usr/bin/python3
"""The launch files' arguments reach the driver's parameters, read with roslaunch --dump-params
(what roslaunch would set, without starting anything): the port, protocol and WitMotion rate
given to pdr.launch, record.launch and split.launch, and the expected rate left to the driver
(it follows witmotion_rate) unless given. split.launch starts its own driver on the walker's
machine and includes pipeline.launch with driver:=false: the include must not set the driver's
parameters a second time (it did, and its default port replaced the one given)."""
import os
import subprocess
import unittest

import rosunit
import yaml

LAUNCH = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def dump(launch_file, *args):
    out = subprocess.run(["roslaunch", "--dump-params", os.path.join(LAUNCH, launch_file)] +
                         list(args), capture_output=True, text=True)
    if out.returncode != 0:
        raise AssertionError("roslaunch --dump-params %s %s: %s" % (launch_file, " ".join(args),
                                                                  out.stderr.strip()))
    return yaml.safe_load(out.stdout) or {}


class LaunchParams(unittest.TestCase):
    def check(self, launch_file, *extra):
        params = dump(launch_file, "port:=/dev/ttyUSB7", "protocol:=witmotion",
                      "witmotion_rate:=50", *extra)
        self.assertEqual(params.get("/imu_driver/port"), "/dev/ttyUSB7", launch_file)
        self.assertEqual(params.get("/imu_driver/protocol"), "witmotion", launch_file)
        self.assertEqual(float(params.get("/imu_driver/witmotion_rate")), 50.0, launch_file)
        self.assertNotIn("/imu_driver/expected_rate", params,
                         launch_file + ": the driver's expected rate follows witmotion_rate")
        given = dump(launch_file, "expected_rate:=200", *extra)
        self.assertEqual(float(given.get("/imu_driver/expected_rate")), 200.0, launch_file)
        self.assertEqual(float(given.get("/imu_driver/witmotion_rate")), 0.0, launch_file)

    def test_pdr_launch(self):
        self.check("pdr.launch")

    def test_record_launch(self):
        self.check("record.launch", "bag:=walk.bag")

    def test_record_launch_driver_alone(self):
        self.check("record.launch", "bag:=walk.bag", "pipeline:=false")

    def test_split_launch(self):
        self.check("split.launch", "walker:=127.0.0.1")


if __name__ == "__main__":
    rosunit.unitrun("pdr_launch", "launch_params", LaunchParams)
