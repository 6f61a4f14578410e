# Sourced by every script: the workspace root and a PATH on which /usr/bin/python3 (with the ROS
# modules) comes before any pyenv or virtualenv python3, which catkin's CMake would otherwise pick.
# shellcheck shell=bash
EXPLORER_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export EXPLORER_ROOT
export PATH="/usr/sbin:/usr/bin:/sbin:/bin:${PATH}"
export ROS_PYTHON_VERSION=3
# Keep ROS logs inside the workspace unless the user chose a place.
export ROS_LOG_DIR="${ROS_LOG_DIR:-${EXPLORER_ROOT}/build/ros_log}"
export ROS_HOME="${ROS_HOME:-${EXPLORER_ROOT}/build/ros_home}"

explorer_log() { printf '[explorer] %s\n' "$*" >&2; }

# Sources the workspace's devel space; its profile scripts read unset variables, so -u is lifted meanwhile.
explorer_source_devel() {
  set +u
  # shellcheck disable=SC1091
  source "${EXPLORER_ROOT}/devel/setup.bash"
  set -u
}
