#!/usr/bin/python3
"""rostest: imu_driver sets a WitMotion module's output rate. imu_emulator stands in for a module
that left the factory at 10 Hz (WitMotion frames on a real pseudo-terminal); it takes the driver's
commands as a module does (unlock, then RRATE; writes while locked ignored). With
~witmotion_rate 100 the published stamps step at about 100 Hz and the driver's diagnostics stay
OK; without it (the control) the module stays at 10 Hz, the diagnostics warn, and the driver,
which expects 100 Hz, learns the module's 10 Hz from the arrivals and stamps at it. A rate set
by another program while the driver is connected is measured and followed."""
import os
import signal
import subprocess
import tempfile
import time
import unittest

import rospy
import rosunit
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from sensor_msgs.msg import Imu


def find(pkg, exe):
    return subprocess.check_output(["catkin_find", pkg, exe], text=True).split()[0]


class Run:
    """An emulator at 10 Hz and a driver on its link, in namespace `ns`."""

    def __init__(self, ns, driver_args):
        self.tmp = tempfile.mkdtemp(prefix="pdr_witmotion_rate_")
        self.link = os.path.join(self.tmp, "imu")
        self.emulator_log = os.path.join(self.tmp, "emulator.stderr")
        self.samples, self.statuses = [], []
        self.sub = rospy.Subscriber("/%s/imu/data_raw" % ns, Imu,
                                    lambda m: self.samples.append((time.time(), m)),
                                    queue_size=2000)
        self.diag = rospy.Subscriber("/diagnostics", DiagnosticArray, self.on_diagnostics,
                                     queue_size=100)
        self.ns = ns
        with open(self.emulator_log, "w") as err:
            self.emulator = subprocess.Popen(
                [find("pdr_sim", "imu_emulator"), "--scenario", "straight_60cm", "--repeat",
                 "--protocol", "witmotion", "--witmotion-rate", "10", "--pty", "--link", self.link],
                stdout=subprocess.DEVNULL, stderr=err)
        deadline = time.time() + 20
        while not os.path.exists(self.link) and time.time() < deadline:
            time.sleep(0.05)
        self.driver = subprocess.Popen(
            [find("pdr_driver", "imu_driver"), "__name:=rate_driver", "__ns:=/" + ns,
             "_port:=" + self.link, "_diagnostic_period:=0.5"] + driver_args,
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)

    def on_diagnostics(self, msg):
        for s in msg.status:
            if s.name.startswith(self.ns + "/rate_driver") and "connection and stream" in s.name:
                self.statuses.append((time.time(), s))

    def measure(self, settle, span):
        """Samples and statuses of `span` seconds, from `settle` s after the first sample
        (self.window: the samples with their receive times)."""
        deadline = time.time() + 30
        while not self.samples and time.time() < deadline:
            time.sleep(0.05)
        start = time.time() + settle
        time.sleep(settle + span)
        end = time.time()
        self.window = [(t, m) for t, m in list(self.samples) if start <= t <= end]
        window = [m for t, m in self.window]
        statuses = [s for t, s in list(self.statuses) if start <= t <= end]
        return window, statuses, end - start

    def stop(self):
        self.driver.send_signal(signal.SIGINT)  # roscpp's clean exit: stdout flushed
        out = self.driver.communicate(timeout=20)[0]
        self.emulator.terminate()
        self.emulator.wait(timeout=20)
        self.sub.unregister()
        self.diag.unregister()
        with open(self.emulator_log) as f:
            return out, f.read()


def stamp_rate(samples):
    stamps = [m.header.stamp.to_sec() for m in samples]
    return (len(stamps) - 1) / (stamps[-1] - stamps[0])


def value(status, key):
    return {kv.key: kv.value for kv in status.values}.get(key)


class WitmotionRate(unittest.TestCase):
    def test_configured_rate_is_published_and_diagnostics_stay_ok(self):
        run = Run("configured", ["_witmotion_rate:=100"])
        try:
            samples, statuses, span = run.measure(settle=3.0, span=5.0)
        finally:
            driver_out, emulator_err = run.stop()
        print("configured: %d samples in %.2f s, stamps at %.2f Hz, %d statuses: %s" % (
            len(samples), span, stamp_rate(samples), len(statuses),
            sorted(set(s.level for s in statuses))))
        self.assertAlmostEqual(len(samples) / span, 100.0, delta=10.0, msg=driver_out)
        self.assertAlmostEqual(stamp_rate(samples), 100.0, delta=5.0)
        self.assertGreaterEqual(len(statuses), 5)
        for s in statuses:
            self.assertEqual(s.level, DiagnosticStatus.OK, s.message)
            self.assertEqual(value(s, "expected rate [Hz]"), "100.00")  # follows ~witmotion_rate
            self.assertIn("output rate 100 Hz (RRATE 0x09) (FF AA 03 09 00)",
                          value(s, "module configuration"))
        # The emulated module saw the unlock, then the rate (WitMotion's FF AA 69 88 B5,
        # FF AA 03 09 00), and nothing it had to ignore.
        lines = [l for l in emulator_err.splitlines() if "module command:" in l]
        self.assertEqual(lines[:2], ["imu_emulator: module command: unlock",
                                     "imu_emulator: module command: RRATE 0x09: output rate 100 Hz"],
                         emulator_err)
        self.assertNotIn("ignored", emulator_err)
        self.assertIn("wrote to the module: unlock (FF AA 69 88 B5), output rate 100 Hz", driver_out)

    def test_control_without_the_parameter_the_module_stays_at_10_hz(self):
        run = Run("unconfigured", [])
        try:
            # The byte clock learns within about 3 s: 8 samples, then 2 s of arrivals.
            samples, statuses, span = run.measure(settle=4.0, span=4.0)
            lags = [t - m.header.stamp.to_sec() for t, m in run.window]
        finally:
            driver_out, emulator_err = run.stop()
        print("control: %d samples in %.2f s, stamps at %.2f Hz, receive - stamp %.3f..%.3f s, "
              "%d statuses: %s" % (len(samples), span, stamp_rate(samples), min(lags), max(lags),
                                   len(statuses), sorted(set(s.level for s in statuses))))
        self.assertAlmostEqual(len(samples) / span, 10.0, delta=2.0, msg=driver_out)
        self.assertNotIn("module command:", emulator_err)
        # Stamped at the module's rate, not at the expected 100 Hz, and close to the arrivals
        # (with 0.01 s apart stamps they fall behind by 0.09 s per sample).
        self.assertAlmostEqual(stamp_rate(samples), 10.0, delta=0.5)
        self.assertGreaterEqual(min(lags), 0.0)
        self.assertLess(max(lags), 0.2)
        self.assertIn("the module streams at", driver_out)
        self.assertIn("not at ~expected_rate 100 Hz: its samples are stamped at 10 Hz", driver_out)
        self.assertGreaterEqual(len(statuses), 4)
        for s in statuses:
            self.assertEqual(s.level, DiagnosticStatus.WARN, s.message)
            self.assertIn("expected 100.0 Hz", s.message)
            self.assertEqual(value(s, "byte clock: stamped at [Hz]"), "10.00")

    def test_a_rate_set_by_another_program_while_connected_is_followed(self):
        # The driver sets 100 Hz at the connection; 4 s later another program (the vendor's app
        # on the same link: here this test, writing to the pseudo-terminal the driver has open)
        # sets 50 Hz. The byte clock sees the arrivals' rate change and stamps at 50 Hz again;
        # at the old period the stamps would step 0.01 s for samples 0.02 s apart and fall behind
        # the arrivals by 0.01 s per sample.
        run = Run("changed", ["_witmotion_rate:=100"])
        try:
            run.measure(settle=4.0, span=0.0)
            fd = os.open(run.link, os.O_WRONLY | os.O_NOCTTY)
            os.write(fd, bytes([0xFF, 0xAA, 0x69, 0x88, 0xB5]))  # unlock
            time.sleep(0.1)
            os.write(fd, bytes([0xFF, 0xAA, 0x03, 0x08, 0x00]))  # RRATE 0x08: 50 Hz
            os.close(fd)
            # Seen by one check of 2 s and taken by the next: within about 6 s.
            samples, statuses, span = run.measure(settle=8.0, span=4.0)
            lags = [t - m.header.stamp.to_sec() for t, m in run.window]
        finally:
            driver_out, emulator_err = run.stop()
        print("changed: %d samples in %.2f s, stamps at %.2f Hz, receive - stamp %.3f..%.3f s, "
              "%d statuses" % (len(samples), span, stamp_rate(samples), min(lags), max(lags),
                               len(statuses)))
        self.assertIn("imu_emulator: module command: RRATE 0x08: output rate 50 Hz", emulator_err)
        self.assertAlmostEqual(len(samples) / span, 50.0, delta=5.0, msg=driver_out)
        self.assertAlmostEqual(stamp_rate(samples), 50.0, delta=2.5)
        self.assertGreaterEqual(min(lags), 0.0)
        self.assertLess(max(lags), 0.2)
        self.assertIn("the module's rate changed while connected", driver_out)
        self.assertGreaterEqual(len(statuses), 4)
        for s in statuses:
            self.assertEqual(value(s, "byte clock: rate changes"), "1")
            self.assertEqual(value(s, "byte clock: stamped at [Hz]"), "50.00")


if __name__ == "__main__":
    rospy.init_node("test_witmotion_rate")
    rosunit.unitrun("pdr_sim", "test_witmotion_rate", WitmotionRate)
