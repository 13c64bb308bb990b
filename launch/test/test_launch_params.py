#!/usr/bin/python3
"""The launch files' arguments reach the driver's parameters, read with roslaunch --dump-params
(what roslaunch would set, without starting anything): the port, protocol and WitMotion rate
given to pdr.launch, record.launch and split.launch, and the expected rate left to the driver
(it follows witmotion_rate) unless given. split.launch starts its own driver on the walker's
machine and includes pipeline.launch with driver:=false: the include must not set the driver's
parameters a second time (it did, and its default port replaced the one given).
The live launch files run on wall time even on a master where replay.launch left /use_sim_time
true, and ./pdr launch makes file arguments given relative to the caller's folder absolute
(roslaunch starts the nodes in ROS_HOME, where map:=maps/... or bag:=walk.bag named nothing)."""
import os
import subprocess
import tempfile
import unittest

import rosunit
import yaml

LAUNCH = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
ROOT = os.path.dirname(os.path.realpath(LAUNCH))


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

    def test_live_launch_files_run_on_wall_time(self):
        for launch_file, extra in (("pdr.launch", []), ("record.launch", ["bag:=/tmp/w.bag"]),
                                   ("split.launch", ["walker:=127.0.0.1"]),
                                   ("demo.launch", ["bag:=/tmp/w.bag"])):
            self.assertIs(dump(launch_file, *extra).get("/use_sim_time"), False, launch_file)
        self.assertIs(dump("replay.launch", "bag:=/tmp/w.bag").get("/use_sim_time"), True)

    def test_smooth_period_reaches_the_particle_filter(self):
        # replay.launch rerun:=true took smooth:= but not smooth_period:=, and roslaunch ignores
        # an argument a file does not declare: the filter kept its 5 s.
        for launch_file, extra in (("pdr.launch", []), ("pipeline.launch", []),
                                   ("replay.launch", ["bag:=/tmp/w.bag", "rerun:=true"])):
            params = dump(launch_file, "smooth:=true", "smooth_period:=2.5", *extra)
            self.assertIs(params.get("/particle_filter/smooth"), True, launch_file)
            self.assertEqual(float(params.get("/particle_filter/smooth_period")), 2.5, launch_file)

    def test_mag_hard_iron_reaches_both_fusion_nodes(self):
        for launch_file in ("pdr.launch", "pipeline.launch"):
            params = dump(launch_file, "mag_hard_iron:=running")
            for node in ("attitude", "steps"):
                self.assertEqual(params.get("/%s/heading/mag_hard_iron" % node), "running",
                                 launch_file)
            self.assertNotIn("/attitude/heading/mag_hard_iron", dump(launch_file), launch_file)

    def test_mag_offset_reaches_both_fusion_nodes(self):
        for launch_file in ("pdr.launch", "pipeline.launch"):
            params = dump(launch_file, "mag_offset:=[1.2e-05, -3.0e-06, 0.0]")
            for node in ("attitude", "steps"):
                self.assertEqual(params.get("/%s/heading/mag_offset" % node),
                                 [1.2e-05, -3.0e-06, 0.0], launch_file)
            self.assertNotIn("/steps/heading/mag_offset", dump(launch_file), launch_file)

    def test_mag_offset_file_reaches_both_fusion_nodes(self):
        # The file as pdr_offline --mag-offset-out writes it.
        with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
            f.write("# comment\nheading:\n  mag_offset: [1.200000e-05, -3.000000e-06, "
                    "0.000000e+00]\n")
        try:
            for launch_file in ("pdr.launch", "pipeline.launch"):
                params = dump(launch_file, "mag_offset_file:=" + f.name)
                for node in ("attitude", "steps"):
                    self.assertEqual(params.get("/%s/heading/mag_offset" % node),
                                     [1.2e-05, -3.0e-06, 0.0], launch_file)
        finally:
            os.unlink(f.name)

    def test_mag_offset_store_reaches_both_fusion_nodes(self):
        for launch_file in ("pdr.launch", "pipeline.launch"):
            params = dump(launch_file, "mag_offset_store:=/phones/a.yaml",
                          "mag_offset_store_interval:=10")
            for node in ("attitude", "steps"):
                self.assertEqual(params.get("/%s/heading/mag_offset_store" % node),
                                 "/phones/a.yaml", launch_file)
            # Only attitude_node writes the store.
            self.assertEqual(params.get("/attitude/heading/mag_offset_store_interval"), 10,
                             launch_file)
            self.assertNotIn("/steps/heading/mag_offset_store_interval", params, launch_file)
            params = dump(launch_file)
            for node in ("attitude", "steps"):
                self.assertNotIn("/%s/heading/mag_offset_store" % node, params, launch_file)
            self.assertNotIn("/attitude/heading/mag_offset_store_interval", params, launch_file)

    def pdr_launch(self, cwd, *args):
        out = subprocess.run([os.path.join(ROOT, "pdr"), "launch"] + list(args), cwd=cwd,
                             capture_output=True, text=True)
        self.assertEqual(out.returncode, 0, out.stderr)
        return out.stdout

    def test_pdr_launch_makes_relative_file_arguments_absolute(self):
        params = yaml.safe_load(self.pdr_launch(
            ROOT, "pdr.launch", "map:=maps/exhibition_hall_2floors.bt", "floor_bounds:=[0, 4, 8]",
            "calibration:=calib.yaml", "rule_base:=/abs/me.yaml", "building:=b.yaml",
            "--dump-params"))
        self.assertEqual(params["/map_loader/map_file"],
                         os.path.join(ROOT, "maps/exhibition_hall_2floors.bt"))
        self.assertEqual(params["/attitude/calibration_file"], os.path.join(ROOT, "calib.yaml"))
        self.assertEqual(params["/step_length/rule_base"], "/abs/me.yaml")
        self.assertEqual(params["/particle_filter/building_file"], os.path.join(ROOT, "b.yaml"))
        with tempfile.TemporaryDirectory() as here:
            here = os.path.realpath(here)
            record = self.pdr_launch(here, "record.launch", "bag:=walk.bag", "--args", "/record")
            self.assertIn("-O " + os.path.join(here, "walk.bag") + " ", record)
            play = self.pdr_launch(here, "replay.launch", "bag:=walk.bag", "--args", "/play")
            self.assertIn(" " + os.path.join(here, "walk.bag"), play)
            # rosparam load reads the file itself, so a relative one must be found from here too.
            with open(os.path.join(here, "phone.yaml"), "w") as f:
                f.write("heading:\n  mag_offset: [1.0e-05, 2.0e-06, 0.0]\n")
            params = yaml.safe_load(self.pdr_launch(here, "pdr.launch",
                                                    "mag_offset_file:=phone.yaml",
                                                    "--dump-params"))
            self.assertEqual(params["/attitude/heading/mag_offset"], [1.0e-05, 2.0e-06, 0.0])
            # The store the node itself reads and writes: from here too (not there yet is fine).
            params = yaml.safe_load(self.pdr_launch(here, "pdr.launch",
                                                    "mag_offset_store:=phones/phone.yaml",
                                                    "--dump-params"))
            for node in ("attitude", "steps"):
                self.assertEqual(params["/%s/heading/mag_offset_store" % node],
                                 os.path.join(here, "phones/phone.yaml"))


if __name__ == "__main__":
    rosunit.unitrun("pdr_launch", "launch_params", LaunchParams)
