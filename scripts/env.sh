# Sourced by the scripts: the system interpreter first (catkin and the ROS tools need Debian's
# /usr/bin/python3), the ROS underlay (/opt/ros/noetic when present, else Debian's /usr), and the
# built workspace overlay when it exists.
PDR_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
PDR_WS="$PDR_ROOT/.ws"
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
unset PYTHONHOME PYTHONPATH VIRTUAL_ENV
# The ROS setup files read unset variables: source them without nounset.
case $- in *u*) _pdr_nounset=1; set +u ;; *) _pdr_nounset=0 ;; esac
if [ -f /opt/ros/noetic/setup.bash ]; then
  # shellcheck disable=SC1091
  source /opt/ros/noetic/setup.bash
fi
if [ -f "$PDR_WS/devel/setup.bash" ]; then
  # shellcheck disable=SC1091
  source "$PDR_WS/devel/setup.bash"
fi
[ "$_pdr_nounset" = 1 ] && set -u
unset _pdr_nounset
export ROS_HOME="${ROS_HOME:-$PDR_WS/ros_home}"
export ROS_LOG_DIR="${ROS_LOG_DIR:-$ROS_HOME/log}"
