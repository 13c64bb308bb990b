#!/usr/bin/env bash
# Builds the catkin workspace out of source in .ws/ (packages linked into .ws/src). Environment:
# PDR_JOBS (parallel jobs, 2), PDR_BUILD_TYPE (RelWithDebInfo), PDR_BUILD_BENCH (OFF; ON builds the
# benchmark programs too). Further arguments go to catkin_make (e.g. --pkg pdr_fusion).
set -euo pipefail
source "$(dirname "$0")/env.sh"
mkdir -p "$PDR_WS/src"
for pkg in "$PDR_ROOT"/*/package.xml; do
  dir=$(dirname "$pkg")
  ln -sfn "$dir" "$PDR_WS/src/$(basename "$dir")"
done
# Drop links to packages that no longer exist.
for link in "$PDR_WS"/src/*; do
  [ -L "$link" ] && [ ! -e "$link" ] && rm -f "$link"
done
jobs="${PDR_JOBS:-2}"
catkin_make -C "$PDR_WS" -j"$jobs" -DPYTHON_EXECUTABLE=/usr/bin/python3 \
  -DCMAKE_BUILD_TYPE="${PDR_BUILD_TYPE:-RelWithDebInfo}" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON \
  -DPDR_BUILD_BENCH="${PDR_BUILD_BENCH:-OFF}" "$@"
