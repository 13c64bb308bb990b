#!/usr/bin/env bash
# The main job on the embedded default: a simulated walk around the default building, streamed
# by the emulator over a pseudo-terminal in the device protocol, through the whole live pipeline
# (driver, attitude, steps, fuzzy step length, particle filter on the map), headless; then the
# summary against the simulator's truth. RVIZ=1 shows it in rviz.
set -euo pipefail
source "$(dirname "$0")/env.sh"
out="$PDR_ROOT/demo_output"
mkdir -p "$out"
rm -f "$out/result.bag" "$out/result.bag.active"

echo "demo: simulating one lap of the loop scenario (maps/exhibition_hall.yaml)"
"$PDR_ROOT/pdr" simulate --scenario loop --seed "${PDR_DEMO_SEED:-1}" \
  --out "$out/walk.bag" --truth "$out/truth_steps.csv"

# A private master on a free port, so a user's running master is left alone.
port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI="http://127.0.0.1:$port"
rviz=false
[ "${RVIZ:-0}" = "1" ] && rviz=true
echo "demo: streaming it through the emulator and the live pipeline in real time (log: demo_output/launch.log)"
roslaunch -p "$port" "$PDR_ROOT/launch/demo.launch" bag:="$out/walk.bag" \
  record:="$out/result.bag" link:="/tmp/pdr_demo_imu_$$" rviz:="$rviz" > "$out/launch.log" 2>&1 || {
  echo "demo: roslaunch failed; last lines of demo_output/launch.log:" >&2
  tail -n 30 "$out/launch.log" >&2
  exit 1
}
[ -f "$out/result.bag" ] || { echo "demo: no result bag was recorded" >&2; exit 1; }
"$PDR_ROOT/pdr" demo-summary --result "$out/result.bag" --truth "$out/walk.bag" \
  --map "$PDR_ROOT/maps/exhibition_hall.yaml" --out "$out"
"$PDR_ROOT/pdr" report "$out/result.bag" --out "$out/report"
