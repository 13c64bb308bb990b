# Sourced by the scripts: the system interpreter first (catkin and the ROS tools need Debian's
# /usr/bin/python3), the ROS underlay (/opt/ros/noetic when present, else Debian's /usr), and the
# built workspace overlay when it exists.
PDR_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
PDR_WS="$PDR_ROOT/.ws"
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
unset PYTHONHOME PYTHONPATH VIRTUAL_ENV
# The ROS setup files read unset variables: source them without nounset.
case $- in *u*) _pdr_nounset=1; set +u ;; *) _pdr_nounset=0 ;; esac
# Sourced from a function so that they see no positional arguments (they parse "$@").
_pdr_source() {
  local file="$1"
  shift
  # shellcheck disable=SC1090
  source "$file"
}
[ -f /opt/ros/noetic/setup.bash ] && _pdr_source /opt/ros/noetic/setup.bash
[ -f "$PDR_WS/devel/setup.bash" ] && _pdr_source "$PDR_WS/devel/setup.bash"
unset -f _pdr_source
[ "$_pdr_nounset" = 1 ] && set -u
unset _pdr_nounset
export ROS_HOME="${ROS_HOME:-$PDR_WS/ros_home}"
export ROS_LOG_DIR="${ROS_LOG_DIR:-$ROS_HOME/log}"
