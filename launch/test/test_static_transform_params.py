#!/usr/bin/python3
"""rostest: static_transform stops at start with a message naming the parameter when a frame is
missing or not a string (a number given as the frame was reported as missing), or an offset is
not a number; with good parameters it publishes the transform on /tf_static."""
import math
import subprocess
import time
import unittest

import rospy
import rosunit
from tf2_msgs.msg import TFMessage

RUNS = [0]


def exe():
    return subprocess.check_output(["catkin_find", "pdr_launch", "static_transform"],
                                   text=True).split()[0]


def run(*args, timeout=30):
    # A fresh node name each run: private parameters of an earlier run stay on the server.
    RUNS[0] += 1
    return subprocess.run([exe(), "__name:=static_transform_%d" % RUNS[0]] + list(args),
                          capture_output=True, text=True, timeout=timeout)


class StaticTransformParams(unittest.TestCase):
    def check(self, args, expected):
        r = run(*args)
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn(expected, r.stdout + r.stderr)

    def test_missing_frame(self):
        self.check(["_parent_frame:=base_link"],
                   "parameters /static_transform_%d/parent_frame and /static_transform_%d/"
                   "child_frame are required" % (RUNS[0] + 1, RUNS[0] + 1))

    def test_frame_of_the_wrong_type(self):
        self.check(["_parent_frame:=5", "_child_frame:=imu_link"],
                   "parameter /static_transform_%d/parent_frame has the wrong type (a frame name)"
                   % (RUNS[0] + 1))

    def test_offset_of_the_wrong_type(self):
        self.check(["_parent_frame:=base_link", "_child_frame:=imu_link", "_yaw:=left"],
                   "parameter /static_transform_%d/yaw has the wrong type" % (RUNS[0] + 1))

    def test_good_parameters_publish_the_transform(self):
        got = []
        sub = rospy.Subscriber("/tf_static", TFMessage, lambda m: got.extend(m.transforms))
        proc = subprocess.Popen([exe(), "__name:=static_transform_good", "_parent_frame:=base_link",
                                 "_child_frame:=imu_link", "_z:=1.0", "_yaw:=%r" % (math.pi / 2)])
        try:
            deadline = time.time() + 20
            while not any(t.child_frame_id == "imu_link" for t in got) and time.time() < deadline:
                time.sleep(0.05)
        finally:
            proc.terminate()
            proc.wait(timeout=20)
            sub.unregister()
        t = [t for t in got if t.child_frame_id == "imu_link"]
        self.assertTrue(t, "no base_link -> imu_link on /tf_static")
        self.assertEqual(t[0].header.frame_id, "base_link")
        self.assertAlmostEqual(t[0].transform.translation.z, 1.0)
        q = t[0].transform.rotation  # yaw pi/2 about z
        self.assertAlmostEqual(q.z, math.sin(math.pi / 4), places=9)
        self.assertAlmostEqual(q.w, math.cos(math.pi / 4), places=9)


if __name__ == "__main__":
    rospy.init_node("test_static_transform_params")
    rosunit.unitrun("pdr_launch", "test_static_transform_params", StaticTransformParams)
