#!/usr/bin/env bash
# roslaunch <machine env-loader="..."> for a machine that runs part of the suite: sets up this
# checkout's ROS environment (scripts/env.sh) on that machine, then runs the command roslaunch
# gives. The checkout must be built there too (make build).
source "$(dirname "$0")/env.sh"
exec "$@"
