#!/usr/bin/python3
"""A stand-in for bluetoothd on a private D-Bus, for test_ble_transport.

There is no Bluetooth controller on the test machines, so the real BlueZ has no device to show.
This program starts its own dbus-daemon at --bus, owns org.bluez on it and serves the part of
BlueZ's D-Bus API a GATT client uses (doc/org.bluez.Device.rst, org.bluez.GattCharacteristic.rst):
ObjectManager.GetManagedObjects on /, Properties.Get/GetAll, Device1.Connect (services resolved
--resolve-delay seconds later), GattCharacteristic1.AcquireNotify (a SOCK_SEQPACKET socket pair,
one notification per packet, as bluetoothd does; refused as bluetoothd refuses it for a
characteristic without the notify flag, or always with --refuse-acquire) and StartNotify (each
notification a PropertiesChanged signal of the characteristic's Value) and, on the write
characteristic (ffe9), WriteValue, each value logged as "write,<hex bytes>,<type option>" (refused
as bluetoothd refuses it where the flags allow no write). Over the socket it sends WitMotion BLE data
frames (20 bytes: 0x55 0x61, then nine int16 little-endian: acceleration, rate, angles), each
raw value written to --log as it is sent, so the test can check what arrives against it. After
--frames frames it hangs up (the device disconnects: the socket closes and the device's
Connected turns false, signalled); a later AcquireNotify or StartNotify starts again.

Prints "ready" on stdout once it serves.
"""
import argparse
import os
import signal
import socket
import struct
import subprocess
import sys

import dbus
import dbus.mainloop.glib
import dbus.service
from gi.repository import GLib

PROPS = "org.freedesktop.DBus.Properties"
NOTIFY_UUID = "0000ffe4-0000-1000-8000-00805f9a34fb"
WRITE_UUID = "0000ffe9-0000-1000-8000-00805f9a34fb"


class Obj(dbus.service.Object):
    def __init__(self, bus, path, interfaces):
        super().__init__(bus, path)
        self.path = path
        self.interfaces = interfaces  # name -> dict of properties

    @dbus.service.signal(PROPS, signature="sa{sv}as")
    def PropertiesChanged(self, iface, changed, invalidated):
        pass

    def set(self, iface, name, value):
        self.interfaces[iface][name] = value
        self.PropertiesChanged(iface, {name: value}, dbus.Array([], signature="s"))

    @dbus.service.method(PROPS, in_signature="ss", out_signature="v")
    def Get(self, iface, name):
        return self.interfaces[iface][name]

    @dbus.service.method(PROPS, in_signature="s", out_signature="a{sv}")
    def GetAll(self, iface):
        return self.interfaces[iface]


class Root(dbus.service.Object):
    def __init__(self, bus, objects):
        super().__init__(bus, "/")
        self.objects = objects

    @dbus.service.method("org.freedesktop.DBus.ObjectManager", out_signature="a{oa{sa{sv}}}")
    def GetManagedObjects(self):
        return {dbus.ObjectPath(o.path): o.interfaces for o in self.objects if o.visible()}


class Device(Obj):
    def __init__(self, bus, path, address, name, connected, resolve_delay, log):
        super().__init__(bus, path, {"org.bluez.Device1": {
            "Address": dbus.String(address), "Name": dbus.String(name),
            "Adapter": dbus.ObjectPath("/org/bluez/hci0"),
            "Connected": dbus.Boolean(connected), "ServicesResolved": dbus.Boolean(connected)}})
        self.resolve_delay = resolve_delay
        self.log = log

    def visible(self):
        return True

    def props(self):
        return self.interfaces["org.bluez.Device1"]

    @dbus.service.method("org.bluez.Device1")
    def Connect(self):
        self.log.write("connect\n")
        self.log.flush()
        self.set("org.bluez.Device1", "Connected", dbus.Boolean(True))
        GLib.timeout_add(int(self.resolve_delay * 1000), self.resolve)

    def resolve(self):
        self.set("org.bluez.Device1", "ServicesResolved", dbus.Boolean(True))
        return False

    def disconnect(self):
        self.set("org.bluez.Device1", "ServicesResolved", dbus.Boolean(False))
        self.set("org.bluez.Device1", "Connected", dbus.Boolean(False))


class Gatt(Obj):
    """A service or characteristic: shown once the device's services are resolved."""

    def __init__(self, bus, path, device, interfaces):
        super().__init__(bus, path, interfaces)
        self.device = device

    def visible(self):
        return bool(self.device.props()["ServicesResolved"])


class Characteristic(Gatt):
    def __init__(self, bus, path, device, service, uuid, flags, args, log):
        super().__init__(bus, path, device, {"org.bluez.GattCharacteristic1": {
            "UUID": dbus.String(uuid), "Service": dbus.ObjectPath(service),
            "Flags": dbus.Array(flags, signature="s")}})
        self.args = args
        self.log = log
        self.sent = 0
        self.peer = None  # AcquireNotify's socket; None: StartNotify's signals
        self.streaming = False

    def flags(self):
        return self.interfaces["org.bluez.GattCharacteristic1"]["Flags"]

    def start(self):
        self.sent = 0
        self.streaming = True
        GLib.timeout_add(int(1000 / self.args.rate), self.notify)

    @dbus.service.method("org.bluez.GattCharacteristic1", in_signature="a{sv}",
                         out_signature="hq")
    def AcquireNotify(self, options):
        if "notify" not in self.flags():
            raise dbus.exceptions.DBusException("Operation is not supported",
                                                name="org.bluez.Error.NotSupported")
        if self.args.refuse_acquire:
            raise dbus.exceptions.DBusException("Notify acquired",
                                                name="org.bluez.Error.NotPermitted")
        ours, theirs = socket.socketpair(socket.AF_UNIX, socket.SOCK_SEQPACKET)
        self.peer = ours
        self.log.write("acquire\n")
        self.start()
        fd = dbus.types.UnixFd(theirs.fileno())  # dbus-python keeps a duplicate
        theirs.close()
        return fd, dbus.UInt16(self.args.mtu)

    @dbus.service.method("org.bluez.GattCharacteristic1")
    def StartNotify(self):
        if "notify" not in self.flags() and "indicate" not in self.flags():
            raise dbus.exceptions.DBusException("Operation is not supported",
                                                name="org.bluez.Error.NotSupported")
        self.peer = None
        self.log.write("startnotify\n")
        self.start()

    @dbus.service.method("org.bluez.GattCharacteristic1", in_signature="aya{sv}")
    def WriteValue(self, value, options):
        if "write" not in self.flags() and "write-without-response" not in self.flags():
            raise dbus.exceptions.DBusException("Write not permitted",
                                                name="org.bluez.Error.NotPermitted")
        self.log.write("write,%s,%s\n" % (bytes(value).hex(), options.get("type", "")))
        self.log.flush()

    def notify(self):
        packet = b""
        for _ in range(self.args.frames_per_notification):
            n = self.args.sequence_start + self.args.sent_total
            raw = [((n * (37 + 11 * k)) % 4001) - 2000 for k in range(9)]
            packet += bytes([0x55, 0x61]) + struct.pack("<9h", *raw)
            self.log.write("frame," + ",".join(str(v) for v in raw) + "\n")
            self.args.sent_total += 1
            self.sent += 1
        self.log.flush()
        if self.peer is not None:
            try:
                self.peer.send(packet)
            except OSError:
                return False
        else:
            self.set("org.bluez.GattCharacteristic1", "Value", dbus.Array(packet, signature="y"))
        if self.sent >= self.args.frames:
            self.log.write("hangup\n")
            self.log.flush()
            if self.peer is not None:
                self.peer.close()
                self.peer = None
            self.streaming = False
            self.device.disconnect()
            return False
        return True


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--bus", required=True, help="unix socket path of the private bus")
    p.add_argument("--log", required=True)
    p.add_argument("--address", default="C8:2E:47:10:20:30")
    p.add_argument("--connected", type=int, default=0)
    p.add_argument("--resolve-delay", type=float, default=0.3)
    p.add_argument("--frames", type=int, default=50, help="frames before hanging up")
    p.add_argument("--frames-per-notification", type=int, default=1)
    p.add_argument("--rate", type=float, default=100.0, help="notifications per second")
    p.add_argument("--mtu", type=int, default=247)
    p.add_argument("--flags", default="read,notify", help="the notify characteristic's flags")
    p.add_argument("--write-flags", default="write-without-response,write",
                   help="the write characteristic's flags")
    p.add_argument("--refuse-acquire", action="store_true",
                   help="AcquireNotify refused (as when another client holds it)")
    p.add_argument("--no-bluez", action="store_true", help="the bus only, nobody owns org.bluez")
    p.add_argument("--sequence-start", type=int, default=0)
    args = p.parse_args()
    args.sent_total = 0

    daemon = subprocess.Popen(
        ["dbus-daemon", "--nofork", "--print-address", "--session",
         "--address=unix:path=" + args.bus], stdout=subprocess.PIPE)
    daemon.stdout.readline()  # the daemon listens
    try:
        dbus.mainloop.glib.DBusGMainLoop(set_as_default=True)
        bus = dbus.bus.BusConnection("unix:path=" + args.bus)
        log = open(args.log, "a")
        if not args.no_bluez:
            name = dbus.service.BusName("org.bluez", bus)  # noqa: F841 (kept while serving)
            dev_path = "/org/bluez/hci0/dev_" + args.address.replace(":", "_")
            dev = Device(bus, dev_path, args.address, "WT901BLE67", bool(args.connected), args.resolve_delay, log)
            other = Device(bus, "/org/bluez/hci0/dev_00_11_22_33_44_55", "00:11:22:33:44:55", "Mi Band",
                           False, args.resolve_delay, log)
            svc = dev_path + "/service000b"
            service = Gatt(bus, svc, dev, {"org.bluez.GattService1": {
                "UUID": dbus.String("0000ffe5-0000-1000-8000-00805f9a34fb"),
                "Primary": dbus.Boolean(True)}})
            write = Characteristic(bus, svc + "/char000c", dev, svc, WRITE_UUID,
                                   args.write_flags.split(","), args, log)
            flags = args.flags.split(",")
            notify = Characteristic(bus, svc + "/char000e", dev, svc, NOTIFY_UUID, flags, args, log)
            Root(bus, [dev, other, service, write, notify])
        loop = GLib.MainLoop()
        # SIGTERM (how the tests stop it) ends the loop, so that the bus daemon is stopped and
        # waited for below: it removes its socket file as it exits, and no test may find that
        # file half gone, nor a daemon left behind.
        GLib.unix_signal_add(GLib.PRIORITY_DEFAULT, signal.SIGTERM, loop.quit)
        print("ready", flush=True)
        loop.run()
    finally:
        daemon.terminate()
        daemon.wait()


if __name__ == "__main__":
    sys.exit(main())
