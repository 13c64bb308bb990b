#!/usr/bin/python3
"""rostest: a bad parameter (wrong type, out of range, bad ~calibration_file) stops attitude_node
or step_node at start with a message naming it, worded as every node of the suite words it
(pdr_driver/ros/params.h): "parameter /node/name has the wrong type", "... = v is outside [lo, hi]".
"""
import os
import subprocess
import tempfile
import unittest

import rospy
import rosunit

RUNS = [0]


def run_node(exe_name, *args, params=None):
    """Runs the node under a fresh name (private parameters of an earlier run stay on the
    server), `params` (private name -> value) set on the server first (a C++ node reads a list
    given as _name:=[...] as a string); returns (node name, completed process)."""
    RUNS[0] += 1
    name = "bad_param_%s_%d" % (exe_name, RUNS[0])
    for key, value in (params or {}).items():
        rospy.set_param("/%s/%s" % (name, key), value)
    exe = subprocess.check_output(["catkin_find", "pdr_fusion", exe_name], text=True).split()[0]
    return "/" + name, subprocess.run([exe, "__name:=" + name] + list(args), capture_output=True,
                                      text=True, timeout=30)


class BadParameters(unittest.TestCase):
    def check(self, exe_name, args, *expected, params=None):
        """`expected`: texts the output must hold, {node} standing for the node's name."""
        node, r = run_node(exe_name, *args, params=params)
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        for e in expected:
            self.assertIn(e.format(node=node), r.stdout + r.stderr)

    def test_missing_file(self):
        self.check("attitude_node", ["_calibration_file:=/nonexistent/calib.yaml"],
                   "parameter {node}/calibration_file: /nonexistent/calib.yaml: cannot open for "
                   "reading")

    def test_bad_field(self):
        with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
            f.write("accelerometer:\n  scale: [1.0, 2.0]\n  bias: [0, 0, 0]\n"
                    "  nonorthogonality: [0, 0, 0]\n")
        try:
            self.check("attitude_node", ["_calibration_file:=" + f.name], f.name,
                       "accelerometer.scale")
        finally:
            os.unlink(f.name)

    def test_both_forms(self):
        self.check("attitude_node",
                   ["_calibration_file:=/tmp/x.yaml", "_calibration/accel/scale:=[1.0, 1.0, 1.0]"],
                   "parameter {node}/calibration_file (/tmp/x.yaml) and {node}/calibration/* are "
                   "both set")

    def test_wrong_type(self):
        # roscpp's NodeHandle::param would read these as the defaults.
        self.check("attitude_node", ["_attitude/damping:=soft"],
                   "parameter {node}/attitude/damping has the wrong type")
        self.check("attitude_node", ["_heading/use_magnetometer:=maybe"],
                   "parameter {node}/heading/use_magnetometer has the wrong type")
        self.check("attitude_node", ["_expected_rate_min:=fast"],
                   "parameter {node}/expected_rate_min has the wrong type")
        self.check("step_node", ["_steps/method:=3"],
                   "parameter {node}/steps/method has the wrong type")
        self.check("step_node", ["_heading_invalid_variance:=big"],
                   "parameter {node}/heading_invalid_variance has the wrong type")
        self.check("step_node", ["_forward_axis:=x"],
                   "parameter {node}/forward_axis = 'x' is neither a list of 3 numbers nor auto")

    def test_out_of_range(self):
        self.check("attitude_node", ["_attitude/crossover_hz:=-1"],
                   "parameter {node}/attitude/crossover_hz = -1 is outside (0, 10]")
        self.check("step_node", ["_steps/stop_slow_fraction:=0.2"],
                   "parameter {node}/steps/stop_slow_fraction = 0.2 is outside [0.3, 3] (or 0 = off)")
        self.check("step_node", ["_max_gap:=0"], "parameter {node}/max_gap = 0 is outside (0, 60]")
        self.check("attitude_node", ["_expected_rate_min:=0"],
                   "parameter {node}/expected_rate_min = 0 is outside (0, inf]")
        self.check("attitude_node", ["_expected_rate_max:=10"],
                   "parameter {node}/expected_rate_max = 10 is outside [50, inf]")
        self.check("step_node", ["_heading_invalid_variance:=0"],
                   "parameter {node}/heading_invalid_variance = 0 is outside (0, inf]")
        self.check("step_node", ["_forward_estimate/max_sigma:=0"],
                   "parameter {node}/forward_estimate/max_sigma = 0 is outside (0, 1]")
        self.check("attitude_node", ["_forward_axis_tolerance:=4"],
                   "parameter {node}/forward_axis_tolerance = 4 is outside (0, 3.14159]")
        self.check("attitude_node", ["_heading/mag_hard_iron_forgetting_time:=0"],
                   "parameter {node}/heading/mag_hard_iron_forgetting_time = 0 is outside "
                   "(0, 1e+06]")
        self.check("step_node", ["_heading/mag_hard_iron_min_excitation:=1.5"],
                   "parameter {node}/heading/mag_hard_iron_min_excitation = 1.5 is outside (0, 1)")

    def test_hard_iron(self):
        # A whole recording's offset (pdr_offline --mag-hard-iron walk) is not a node's to fit.
        self.check("attitude_node", ["_heading/mag_hard_iron:=walk"],
                   "parameter {node}/heading/mag_hard_iron = 'walk': each walk's own hard-iron "
                   "offset is fitted over the whole recording (pdr_offline --mag-hard-iron walk); "
                   "a node cannot see the walk ahead")
        self.check("step_node", ["_heading/mag_hard_iron:=1"],
                   "parameter {node}/heading/mag_hard_iron has the wrong type")
        # A known offset: three numbers, finite; its weight as the running estimate's start.
        self.check("attitude_node", [], "parameter {node}/heading/mag_offset must be a list of 3 "
                   "numbers", params={"heading/mag_offset": [1e-5, -2e-5]})
        self.check("step_node", [], "parameter {node}/heading/mag_offset must be 3 finite numbers",
                   params={"heading/mag_offset": [1e-5, float("nan"), 0.0]})
        self.check("attitude_node", ["_heading/mag_hard_iron_prior_time:=-1"],
                   "parameter {node}/heading/mag_hard_iron_prior_time = -1 is outside [0, 1e+06]")

    def test_mag_offset_store(self):
        # A phone's offset kept across sessions: both nodes read it at the start.
        with tempfile.TemporaryDirectory() as d:
            store = os.path.join(d, "phone.yaml")
            with open(store, "w") as f:
                f.write("heading:\n  mag_offset: [1.0e-05, 2.0e-05]\n")
            for exe in ("attitude_node", "step_node"):
                self.check(exe, ["_heading/mag_offset_store:=" + store],
                           "parameter {node}/heading/mag_offset_store: " + store +
                           ": field 'heading.mag_offset' (line 2) is not a list of 3 numbers")
            with open(store, "w") as f:
                f.write("heading:\n  mag_offset: [1.0e-05, 2.0e-05, 0.0]\n")
            for exe in ("attitude_node", "step_node"):
                self.check(exe, ["_heading/mag_offset_store:=" + store],
                           "parameter {node}/heading/mag_offset_store (" + store + ", which holds "
                           "an offset) and {node}/heading/mag_offset are both set: give the offset "
                           "one way", params={"heading/mag_offset": [1e-5, 0.0, 0.0]})
        self.check("step_node", [], "parameter {node}/heading/mag_offset_store is empty (omit it "
                   "for no store)", params={"heading/mag_offset_store": ""})
        self.check("attitude_node", ["_heading/mag_offset_store:=/tmp/x.yaml",
                                     "_heading/mag_offset_store_interval:=0"],
                   "parameter {node}/heading/mag_offset_store_interval = 0 is outside (0, inf]")
        self.check("step_node", ["_heading/mag_offset_store_interval:=-5"],
                   "parameter {node}/heading/mag_offset_store_interval = -5 is outside (0, inf]")
        self.check("attitude_node", ["_heading/mag_offset_store:=3"],
                   "parameter {node}/heading/mag_offset_store has the wrong type")

    def test_bad_list_and_name(self):
        self.check("step_node", [], "parameter {node}/forward_axis must be a list of 3 numbers",
                   params={"forward_axis": [1.0, 0.0]})
        self.check("attitude_node", ["_placement:=pocket"],
                   "parameter {node}/placement = 'pocket' is not one of: waist, handheld")
        self.check("step_node", ["_steps/method:=peaks"],
                   "parameter {node}/steps/method = 'peaks' is not one of")
        self.check("attitude_node", ["_heading/mag_hard_iron:=fitted"],
                   "parameter {node}/heading/mag_hard_iron = 'fitted' is not one of: none, running")
        self.check("step_node", ["_heading/mag_hard_iron_before:=later"],
                   "parameter {node}/heading/mag_hard_iron_before = 'later' is not one of: "
                   "uncorrected, wait")
        self.check("attitude_node", [],
                   "parameter {node}/calibration/gyro is not a valid sensor error model",
                   params={"calibration/gyro/scale": [1.0, 0.0, 1.0]})


if __name__ == "__main__":
    rosunit.unitrun("pdr_fusion", "bad_parameters", BadParameters)
