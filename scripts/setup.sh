#!/usr/bin/env bash
# Installs the Debian packages listed in scripts/deps.txt that are missing (apt-get; sudo when not
# root). On Ubuntu 20.04 with ROS Noetic under /opt/ros/noetic the ROS packages come from there and
# only the non-ROS libraries are checked (untested here: no such machine).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH

mapfile -t wanted < <(grep -v '^\s*#' "$here/deps.txt" | sed '/^\s*$/d')
if [ -f /opt/ros/noetic/setup.bash ]; then
  # Noetic provides the ROS side; keep the plain libraries and tools only.
  mapfile -t wanted < <(printf '%s\n' "${wanted[@]}" | grep -v -E '^(catkin|ros-|rosbash|python3-ros|lib(tf2|diagnostic|nodelet|std-srvs)|pluginlib|rviz)')
fi

missing=()
for p in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "setup: installing ${#missing[@]} missing packages: ${missing[*]}"
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
