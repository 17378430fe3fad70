# Sourced by the Makefile and scripts: Debian's Python first, then the workspace's setup.
export PATH="/usr/bin:/bin:${PATH}"
_hmd_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# ROS's profile scripts read unset variables; relax `set -u` while they run.
_hmd_flags="$-"
set +u
# shellcheck disable=SC1091
source "${_hmd_root}/catkin_ws/devel/setup.bash"
[[ "$_hmd_flags" == *u* ]] && set -u
export ROS_LOG_DIR="${ROS_LOG_DIR:-${_hmd_root}/catkin_ws/build/ros_log}"
unset _hmd_flags
