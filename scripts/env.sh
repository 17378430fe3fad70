# Sourced by the Makefile and scripts: Debian's Python first, then the workspace's setup.
export PATH="/usr/bin:/bin:${PATH}"
_hmd_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck disable=SC1091
source "${_hmd_root}/catkin_ws/devel/setup.bash"
export ROS_LOG_DIR="${ROS_LOG_DIR:-${_hmd_root}/catkin_ws/build/ros_log}"
