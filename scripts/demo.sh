#!/usr/bin/env bash
# The main job on the embedded default: a simulated walk around the default building.
# For now (see README: what works) the simulator alone: it walks the loop scenario through
# maps/exhibition_hall.yaml and writes the bag and the true steps into demo_output/.
set -euo pipefail
source "$(dirname "$0")/env.sh"
out="$PDR_ROOT/demo_output"
mkdir -p "$out"
"$PDR_ROOT/pdr" simulate --scenario loop --duration "${PDR_DEMO_SECONDS:-120}" --seed 1 \
  --out "$out/walk.bag" --truth "$out/truth_steps.csv"
echo "demo: the bag holds imu/data_raw, imu/mag and the truth; inspect it with"
echo "  ./pdr exec rosbag info demo_output/walk.bag"
