#!/usr/bin/python3
"""rostest: imu_driver on port ble://... reads a WitMotion BLE module's notifications through
BlueZ's D-Bus API (fake_bluez.py on a private bus: there is no Bluetooth controller here),
publishes every frame on imu/data_raw as sent, and reconnects after the device hangs up; with
~witmotion_rate it writes the module's unlock and output-rate commands to the write characteristic
after every connection."""
import math
import os
import signal
import subprocess
import tempfile
import time
import unittest

import rospy
import rosunit
from sensor_msgs.msg import Imu

HERE = os.path.dirname(os.path.abspath(__file__))
ADDRESS = "C8:2E:47:10:20:30"
FRAMES = 60  # before each hang-up


def driver_exe():
    exe = os.path.join(os.environ.get("PDR_DRIVER_BIN", ""), "imu_driver")
    if not os.path.exists(exe):
        exe = subprocess.check_output(["catkin_find", "pdr_driver", "imu_driver"], text=True).split()[0]
    return exe


def sent_frames(log):
    with open(log) as f:
        return [[int(v) for v in line.split(",")[1:]] for line in f if line.startswith("frame,")]


class BleDriver(unittest.TestCase):
    def test_publishes_every_notified_frame_and_reconnects(self):
        tmp = tempfile.mkdtemp(prefix="pdr_ble_driver_")
        bus, log = os.path.join(tmp, "bus"), os.path.join(tmp, "log")
        received = []
        rospy.Subscriber("imu/data_raw", Imu, received.append, queue_size=1000)
        env = dict(os.environ, DBUS_SYSTEM_BUS_ADDRESS="unix:path=" + bus)
        # The driver first: it starts before BlueZ is there and must retry, naming why.
        driver = subprocess.Popen(
            [driver_exe(), "__name:=ble_driver", "_port:=ble://" + ADDRESS, "_protocol:=witmotion",
             "_frame_id:=ble_imu", "_timeout:=2.0", "_witmotion_rate:=100"],
            env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        time.sleep(1.5)
        fake = subprocess.Popen(
            ["/usr/bin/python3", os.path.join(HERE, "fake_bluez.py"), "--bus", bus, "--log", log,
             "--address", ADDRESS, "--frames", str(FRAMES), "--rate", "100"],
            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        try:
            self.assertEqual(fake.stdout.readline().strip(), "ready")
            deadline = time.time() + 60
            while len(received) < 2 * FRAMES and time.time() < deadline and not rospy.is_shutdown():
                time.sleep(0.1)
        finally:
            driver.send_signal(signal.SIGINT)  # roscpp's clean exit: stdout flushed
            output = driver.communicate(timeout=20)[0]
            fake.terminate()
            fake.wait(timeout=20)
        self.assertGreaterEqual(len(received), 2 * FRAMES, output)
        sent = sent_frames(log)
        with open(log) as f:
            events = [line.strip() for line in f if not line.startswith("frame,")]
        self.assertGreaterEqual(events.count("hangup"), 1, events)
        # Every frame of both connections, in order, decoded as WitMotion's document defines
        # the BLE data frame (int16 / 32768 x 16 g and x 2000 deg/s).
        g = 9.80665
        for i, m in enumerate(received[:2 * FRAMES]):
            raw = sent[i]
            self.assertEqual(m.header.frame_id, "ble_imu")
            a = (m.linear_acceleration.x, m.linear_acceleration.y, m.linear_acceleration.z)
            w = (m.angular_velocity.x, m.angular_velocity.y, m.angular_velocity.z)
            for k in range(3):
                self.assertAlmostEqual(a[k], raw[k] / 32768.0 * 16.0 * g, places=6, msg="sample %d" % i)
                self.assertAlmostEqual(w[k], raw[3 + k] / 32768.0 * 2000.0 * math.pi / 180.0,
                                       places=6, msg="sample %d" % i)
        # Stamps rise through the reconnection.
        stamps = [m.header.stamp.to_sec() for m in received]
        self.assertTrue(all(b > a for a, b in zip(stamps, stamps[1:])))
        # Before the bus was there: the reason, and the driver kept trying.
        self.assertIn("cannot open ble://" + ADDRESS, output)
        self.assertIn("cannot reach the system D-Bus", output)
        # The hang-up is reported as a lost link, and the device was connected again.
        self.assertIn("link to ble://" + ADDRESS, output)
        self.assertGreaterEqual(events.count("connect"), 2, events)
        # Right after each of the first two connections (the notify socket acquired), WitMotion's
        # unlock FF AA 69 88 B5 and RRATE (0x03) = 0x09 (100 Hz), in that order, acknowledged.
        # (The fake's hang-up may fall among them on a loaded machine: left out.)
        steps = [e for e in events if e != "hangup"]
        acquired = [i for i, e in enumerate(steps) if e == "acquire"]
        self.assertGreaterEqual(len(acquired), 2, events)
        for i in acquired[:2]:
            self.assertEqual(steps[i + 1:i + 3],
                             ["write,ffaa6988b5,request", "write,ffaa030900,request"], events)
        writes = [e for e in events if e.startswith("write,")]
        self.assertLessEqual(len(writes), 2 * len(acquired), events)
        self.assertIn("wrote to the module: unlock (FF AA 69 88 B5), "
                      "output rate 100 Hz (RRATE 0x09) (FF AA 03 09 00)", output)


if __name__ == "__main__":
    rospy.init_node("test_ble_driver")
    rosunit.unitrun("pdr_driver", "test_ble_driver", BleDriver)
