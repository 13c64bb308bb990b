#!/usr/bin/python3
"""rostest: the driver and the pipeline as two machines of one ROS graph.

The walker's computer is a Linux network namespace joined to this one by a virtual Ethernet
pair (10.213.77.2 there, 10.213.77.1 here): the driver runs inside it with ROS_MASTER_URI and
ROS_IP set as on a real walker, the pipeline runs here with its own ROS_IP. Distinct loopback
addresses would not do: roscpp binds to 127.0.0.1 whenever ROS_IP is a loopback address. Checks
that the master lists each node at its machine's address and that steps computed here from the
walker's samples reach the test. Needs root (network namespaces); skips saying so otherwise.
"""
import os
import subprocess
import time
import unittest
from urllib.parse import urlparse

import rosgraph
import rospy
import rosunit
from pdr_msgs.msg import Step


def find(pkg, exe):
    return subprocess.check_output(["catkin_find", pkg, exe], text=True).split()[0]


HERE, WALKER = "10.213.77.1", "10.213.77.2"


def sh(*args):
    return subprocess.run(list(args), capture_output=True, text=True)


class SplitMachines(unittest.TestCase):
    def setUp(self):
        self.procs = []
        tag = str(os.getpid() % 100000)
        self.netns, self.veth = "pdr_walker_" + tag, "pdrw" + tag
        if os.geteuid() != 0:
            self.skipTest("needs root to create a network namespace for the walker machine")
        steps = [["ip", "netns", "add", self.netns],
                 ["ip", "link", "add", self.veth, "type", "veth", "peer", "name", self.veth + "p"],
                 ["ip", "link", "set", self.veth + "p", "netns", self.netns],
                 ["ip", "addr", "add", HERE + "/24", "dev", self.veth],
                 ["ip", "link", "set", self.veth, "up"],
                 ["ip", "netns", "exec", self.netns, "ip", "addr", "add", WALKER + "/24", "dev",
                  self.veth + "p"],
                 ["ip", "netns", "exec", self.netns, "ip", "link", "set", self.veth + "p", "up"],
                 ["ip", "netns", "exec", self.netns, "ip", "link", "set", "lo", "up"]]
        for cmd in steps:
            r = sh(*cmd)
            if r.returncode != 0:
                self.cleanNetwork()
                self.skipTest("cannot build the walker's network namespace (%s: %s)"
                              % (" ".join(cmd), r.stderr.strip()))

    def cleanNetwork(self):
        sh("ip", "netns", "del", self.netns)
        sh("ip", "link", "del", self.veth)

    def tearDown(self):
        for p in reversed(self.procs):
            p.terminate()
        for p in self.procs:
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                p.kill()
        self.cleanNetwork()

    def start(self, args, ros_ip, netns=None):
        port = urlparse(os.environ["ROS_MASTER_URI"]).port
        env = dict(os.environ, ROS_IP=ros_ip, ROS_MASTER_URI="http://%s:%d" % (HERE, port))
        env.pop("ROS_HOSTNAME", None)
        if netns:
            args = ["ip", "netns", "exec", netns] + args
        p = subprocess.Popen(args, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)
        self.procs.append(p)
        return p

    def test_driver_on_the_walker_machine_pipeline_on_this_one(self):
        link = "/tmp/pdr_split_imu_%d" % os.getpid()
        # The module's serial link, here a pty the walker's driver opens (a namespace shares the
        # file system).
        self.start([find("pdr_sim", "imu_emulator"), "--scenario", "straight_60cm", "--pty",
                    "--link", link, "--protocol", "pdr", "--start-delay", "3"], HERE)
        self.start([find("pdr_driver", "imu_driver"), "__name:=walker_driver", "_port:=" + link,
                    "_protocol:=pdr"], WALKER, netns=self.netns)
        self.start(["roslaunch", "--wait", "pdr_launch", "pipeline.launch", "driver:=false",
                    "initial_mode:=pose", "initial_x:=5.0", "initial_y:=5.0"], HERE)
        steps = []
        rospy.Subscriber("pdr/steps", Step, steps.append)
        master = rosgraph.Master("/test_split_machines")
        deadline = time.time() + 90.0
        hosts = {}
        while time.time() < deadline and len(steps) < 15:
            # The pipeline runs as nodelets in one process (pipeline.launch's default).
            for node in ("/walker_driver", "/pdr_manager"):
                try:
                    hosts[node] = urlparse(master.lookupNode(node)).hostname
                except rosgraph.MasterError:
                    pass
            time.sleep(0.2)
        self.assertEqual(hosts.get("/walker_driver"), WALKER, hosts)
        self.assertEqual(hosts.get("/pdr_manager"), HERE, hosts)
        # The samples crossed from the walker to this machine, the steps from here to the test.
        pubs = dict(master.getSystemState()[0])
        self.assertIn("/walker_driver", pubs.get("/imu/data_raw", []))
        self.assertGreaterEqual(len(steps), 15, "steps received: %d" % len(steps))
        print("[ FIGURE ] split machines (driver in a network namespace at %s, pipeline at %s): "
              "%d steps received" % (WALKER, HERE, len(steps)))


if __name__ == "__main__":
    rospy.init_node("test_split_machines")
    rosunit.unitrun("pdr_launch", "split_machines", SplitMachines)
