#!/usr/bin/python3
"""rostest: an invalid parameter stops imu_driver at start with a message naming it."""
import os
import subprocess
import unittest

import rosunit


RUNS = [0]


def run_driver(*args):
    # A fresh node name each run: private parameters of an earlier run stay on the server.
    RUNS[0] += 1
    exe = os.path.join(os.environ.get("PDR_DRIVER_BIN", ""), "imu_driver")
    if not os.path.exists(exe):
        exe = subprocess.check_output(["catkin_find", "pdr_driver", "imu_driver"], text=True).split()[0]
    return subprocess.run([exe, "__name:=bad_param_driver_%d" % RUNS[0]] + list(args), capture_output=True,
                          text=True, timeout=30)


class BadParameters(unittest.TestCase):
    def check(self, args, expected):
        r = run_driver(*args)
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn(expected, r.stdout + r.stderr)

    def test_range(self):
        self.check(["_port:=/dev/null", "_accel_range_g:=12"],
                   "parameter ~accel_range_g = 12: not a range the modules offer (allowed: 2, 4, 8, 16 g)")

    def test_protocol(self):
        self.check(["_port:=/dev/null", "_protocol:=nmea"],
                   "parameter ~protocol = 'nmea': unknown (allowed: witmotion, pdr, csv)")

    def test_port(self):
        self.check(["_port:=bt://x"], "parameter ~port = 'bt://x'")
        self.check([], "parameter ~port is not set")

    def test_wrong_type(self):
        # roscpp's NodeHandle::param would read these as the defaults (100 Hz, 'pdr').
        r = run_driver("_port:=/dev/null", "_expected_rate:=fast")
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn("expected_rate has the wrong type", r.stdout + r.stderr)
        r = run_driver("_port:=/dev/null", "_protocol:=7")
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn("protocol has the wrong type", r.stdout + r.stderr)

    def test_csv_layout(self):
        self.check(["_port:=udp://:5555", "_protocol:=csv", "_csv_columns:=t,ax,ay,az,gx,gy"],
                   "parameter ~csv_columns = 't,ax,ay,az,gx,gy': the triad gx gy gz is incomplete")
        self.check(["_port:=udp://:5555", "_protocol:=csv", "_csv_accel_unit:=m/s^2"],
                   "parameter ~csv_accel_unit = 'm/s^2': unknown (allowed: g, mps2)")
        self.check(["_port:=udp://:5555", "_protocol:=csv", "_csv_pressure_unit:=atm"],
                   "parameter ~csv_pressure_unit = 'atm': unknown (allowed: Pa, hPa, kPa, mbar)")

    def test_witmotion_rate(self):
        self.check(["_port:=/dev/null", "_witmotion_rate:=125"],
                   "parameter ~witmotion_rate = 125: no WitMotion output rate (allowed: 0.2, 0.5, 1, 2, 5, "
                   "10, 20, 50, 100, 200 Hz, or 0 to leave the module as it is)")
        self.check(["_port:=udp://:5555", "_witmotion_rate:=100"],
                   "parameter ~witmotion_rate = 100: the port udp://:5555 only receives")
        self.check(["_port:=/dev/null", "_protocol:=pdr", "_witmotion_rate:=100"],
                   "parameter ~witmotion_rate = 100: configures WitMotion modules only, not the pdr protocol")

    def test_timeout(self):
        # params.h's wording, the node's resolved name: "parameter /node/name = v is outside (lo, hi]".
        self.check(["_port:=/dev/null", "_timeout:=-1.0"],
                   "parameter /bad_param_driver_%d/timeout = -1 is outside (0, 60]" % (RUNS[0] + 1))
        self.check(["_port:=/dev/null", "_timeout:=0"],
                   "parameter /bad_param_driver_%d/timeout = 0 is outside (0, 60]" % (RUNS[0] + 1))
        self.check(["_port:=/dev/null", "_timeout:=60.5"],
                   "parameter /bad_param_driver_%d/timeout = 60.5 is outside (0, 60]" % (RUNS[0] + 1))

    def test_range_from_another_parameter(self):
        self.check(["_port:=/dev/null", "_reconnect_min_delay:=1.0", "_reconnect_max_delay:=0.5"],
                   "parameter /bad_param_driver_%d/reconnect_max_delay = 0.5 is outside [1, 60]"
                   % (RUNS[0] + 1))
        self.check(["_port:=/dev/null", "_linear_acceleration_stddev:=-0.1"],
                   "parameter /bad_param_driver_%d/linear_acceleration_stddev = -0.1 is outside [0, 100]"
                   % (RUNS[0] + 1))


if __name__ == "__main__":
    rosunit.unitrun("pdr_driver", "bad_parameters", BadParameters)
