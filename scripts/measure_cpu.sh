#!/usr/bin/env bash
# ./pdr measure-cpu [--seconds N] [--separate]
# Runs the demo (a simulated loop walk streamed by imu_emulator at 100 Hz over a pseudo-terminal
# through the whole live pipeline, particle filter with up to 2000 particles; nothing recorded,
# no rviz) on a private master and prints the CPU time (user + sys, from /proc/<pid>/stat) that
# the suite's processes spend per IMU message over N seconds of streaming. Counted: every process
# roslaunch starts except imu_emulator (the stand-in for the device), rosmaster and rosout;
# roslaunch itself is not counted either. IMU messages: the driver's own "samples published"
# count (its diagnostics) over the same window. A measurement, not a test: it asserts nothing.
set -euo pipefail
seconds=30
mode=nodelets
usage() {
  echo "usage: ./pdr measure-cpu [--seconds N] [--separate]"
  echo "  --seconds N  length of the measured window of streaming (default 30, 5..600)"
  echo "  --separate   one process per component (nodelets:=false) instead of one nodelet process"
}
while [ $# -gt 0 ]; do
  case "$1" in
    -h | --help) usage; exit 0 ;;
    --seconds)
      [ $# -ge 2 ] || { echo "measure-cpu: --seconds needs a value" >&2; exit 2; }
      seconds="$2"; shift 2 ;;
    --separate) mode=separate; shift ;;
    *) echo "measure-cpu: unknown argument '$1' (--help lists them)" >&2; exit 2 ;;
  esac
done
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -lt 5 ] || [ "$seconds" -gt 600 ]; then
  echo "measure-cpu: --seconds must be a whole number in [5, 600], got '$seconds'" >&2
  exit 2
fi

source "$(dirname "$0")/env.sh"
[ -x "$PDR_WS/devel/lib/pdr_sim/pdr_simulate" ] || {
  echo "measure-cpu: the workspace is not built yet: run 'make build' first" >&2
  exit 2
}

tmp=$(mktemp -d /tmp/pdr_measure_cpu.XXXXXX)
launch_pid=""
cleanup() {
  if [ -n "$launch_pid" ] && kill -0 "$launch_pid" 2>/dev/null; then
    kill -INT "$launch_pid" 2>/dev/null || true
    for _ in $(seq 1 100); do kill -0 "$launch_pid" 2>/dev/null || break; sleep 0.1; done
    kill -TERM "$launch_pid" 2>/dev/null || true
  fi
  rm -rf "$tmp"
}
trap cleanup EXIT

warmup=8  # [s] of streaming before the window: tilt initialised, map loaded, filter running
walk=$((warmup + seconds + 10))
echo "measure-cpu: simulating ${walk} s of the loop walk (100 Hz)"
"$PDR_ROOT/pdr" simulate --scenario loop --seed 1 --duration "$walk" --out "$tmp/walk.bag" \
  >"$tmp/simulate.log" 2>&1 || { cat "$tmp/simulate.log" >&2; exit 1; }

port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI="http://127.0.0.1:$port"
nodelets=true
[ "$mode" = separate ] && nodelets=false
echo "measure-cpu: demo.launch nodelets:=$nodelets on a private master (port $port)"
roslaunch -p "$port" "$PDR_ROOT/launch/demo.launch" bag:="$tmp/walk.bag" record:="" \
  link:="$tmp/imu" nodelets:="$nodelets" >"$tmp/launch.log" 2>&1 &
launch_pid=$!

# Wait for the master (rospy would complain while it is not up yet).
for _ in $(seq 1 100); do
  /usr/bin/python3 -c "import socket,sys; socket.create_connection(('127.0.0.1', $port), 0.2)" \
    2>/dev/null && break
  sleep 0.1
done

# The measuring side: reads the driver's diagnostics and /proc; a rospy process outside the
# launch tree, so it is not counted.
/usr/bin/python3 - "$launch_pid" "$seconds" "$warmup" "$mode" <<'PY' || {
import os, sys, time, platform
import rospy
from diagnostic_msgs.msg import DiagnosticArray

launch_pid, seconds, warmup, mode = int(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
tck = os.sysconf("SC_CLK_TCK")
EXCLUDED = ("imu_emulator", "rosmaster", "rosout")

def stat(pid):
    with open("/proc/%d/stat" % pid) as f:
        s = f.read()
    rest = s[s.rindex(")") + 2:].split()  # fields after "(comm)": state is field 3
    return int(rest[1]), int(rest[11]), int(rest[12])  # ppid, utime, stime [ticks]

def label(pid):
    with open("/proc/%d/cmdline" % pid, "rb") as f:
        argv = [a.decode(errors="replace") for a in f.read().split(b"\0") if a]
    exe = os.path.basename(argv[0]) if argv else "?"
    if exe.startswith("python"):
        exe = os.path.basename(argv[1]) if len(argv) > 1 else exe
    name = next((a[len("__name:="):] for a in argv if a.startswith("__name:=")), "")
    return exe, name

def suite():
    """pid -> (label, ticks) for the descendants of roslaunch, minus the excluded ones."""
    kids = {}
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                ppid, ut, st = stat(int(d))
                kids.setdefault(ppid, []).append((int(d), ut + st))
            except (OSError, ValueError, IndexError):
                pass
    out, todo = {}, [launch_pid]
    while todo:
        for pid, ticks in kids.get(todo.pop(), []):
            todo.append(pid)
            try:
                exe, name = label(pid)
            except OSError:
                continue
            if exe in EXCLUDED or name in EXCLUDED:
                continue
            out[pid] = ("%s %s" % (exe, name)).strip(), ticks
    return out

state = {"first": None, "a": None, "b": None, "particles": None}

def on_diag(msg):
    now = time.monotonic()
    for s in msg.status:
        values = {kv.key: kv.value for kv in s.values}
        if s.name.endswith("particle filter") and "particles" in values:
            state["particles"] = values["particles"]
        if not s.name.endswith("imu_driver: connection and stream"):
            continue
        n = int(values.get("samples published", "0"))
        if n == 0 or state["b"] is not None:
            continue
        if state["first"] is None:
            state["first"] = now
        elif state["a"] is None and now - state["first"] >= warmup:
            state["a"] = (now, n, suite())
        elif state["a"] is not None and now - state["a"][0] >= seconds:
            state["b"] = (now, n, suite())

rospy.init_node("measure_cpu", anonymous=True, disable_signals=True)
rospy.Subscriber("/diagnostics", DiagnosticArray, on_diag, queue_size=100)
deadline = time.monotonic() + 60 + warmup + seconds + 30
while state["b"] is None:
    if time.monotonic() > deadline:
        sys.exit("measure-cpu: no driver diagnostics with samples (see the launch log)")
    time.sleep(0.1)
(ta, na, pa), (tb, nb, pb) = state["a"], state["b"]
messages = nb - na
if messages <= 0:
    sys.exit("measure-cpu: the driver published no samples in the window")
rows, total = [], 0
for pid, (name, ticks) in sorted(pb.items()):
    if pid not in pa:
        print("  note: %s (pid %d) started inside the window: not counted" % (name, pid))
        continue
    d = ticks - pa[pid][1]
    total += d
    rows.append((d, name, pid))
for pid, (name, _) in pa.items():
    if pid not in pb:
        print("  note: %s (pid %d) ended inside the window: not counted" % (name, pid))
cpu_s = total / tck
per_msg_us = 1e6 * cpu_s / messages
model = "unknown CPU"
try:
    with open("/proc/cpuinfo") as f:
        model = next(l.split(":", 1)[1].strip() for l in f if l.startswith("model name"))
except (OSError, StopIteration):
    pass
print("measure-cpu: %s, %.1f s window, %d IMU messages (%.1f Hz), particle filter: %s particles"
      % ("one nodelet manager" if mode == "nodelets" else "separate processes", tb - ta,
         messages, messages / (tb - ta), state["particles"] or "?"))
for d, name, pid in sorted(rows, reverse=True):
    print("  %-45s %8.3f s  %7.1f us/msg" % (name, d / tck, 1e6 * d / tck / messages))
print("  %-45s %8.3f s  %7.1f us/msg" % ("total (%d processes)" % len(rows), cpu_s, per_msg_us))
print("machine: %s, %d cores, %s %s" % (model, os.cpu_count(), platform.system(), platform.release()))
print("CPU per IMU message: %.0f us (%s)" % (per_msg_us, mode))
PY
  echo "measure-cpu: measurement failed; last lines of the launch log:" >&2
  tail -n 20 "$tmp/launch.log" >&2
  exit 1
}
