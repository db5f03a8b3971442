#!/usr/bin/env bash
# Installs what the workspace needs and builds it, from a clean clone.
#   bash tools/setup.sh [--role sim|remote|robot] [--dry-run] [--system debian-12|ubuntu-20.04]
#
#   Debian 12 (role sim, the only one there): ROS 1 from Debian's own packages; the navigation
#     stack and the TurtleBot3 packages (underlay.rosinstall) built from source once into the
#     underlay .ws/underlay; then this workspace on top, with the Pixy driver beside it.
#   Ubuntu 20.04 with ROS Noetic, in the catkin workspace the README creates:
#     --role remote (default): the remote PC; rosdep installs gmapping, amcl, move_base,
#       map_server, the planners and turtlebot3_* from apt, as the package.xml files declare.
#     --role robot: the TurtleBot's Raspberry Pi; the .rosinstall sources beside this
#       repository (LDS driver, raspicam_node, pixy_ros), turtlebot3_bringup from apt,
#       the Pixy's and the OpenCR's udev rules.
#   --dry-run prints every command instead of running it (nothing is installed or built);
#   --system pretends to be that system, to read what setup does there.
# Python tools from PyPI go into a venv that sees the system's ROS modules.
# Safe to run again: every step is skipped when it is already done.
set -euo pipefail

# shellcheck source=tools/workspace.sh
source "$(dirname "${BASH_SOURCE[0]}")/workspace.sh"
ROOT="$TOKEN_ROOT"
# ROS modules exist for the system interpreter only; another python3 on PATH cannot import them.
export PATH="/usr/bin:$PATH"

ROLE="" DRY_RUN=false SYSTEM=""
while [ $# -gt 0 ]; do
  case "$1" in
    --role) ROLE="$2"; shift 2 ;;
    --dry-run) DRY_RUN=true; shift ;;
    --system) SYSTEM="$2"; shift 2 ;;
    -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
    *) echo "setup.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
if [ -z "$SYSTEM" ]; then . /etc/os-release; SYSTEM="${ID}-${VERSION_ID}"; fi

# shellcheck source=tools/sources.sh
source "$TOKEN_ROOT/tools/sources.sh"
as_root() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }
quietly() { "$@" >/dev/null; }
# True when a step must run: always in a dry run, else when the test says it is not done yet.
todo() { $DRY_RUN || ! "$@"; }

DEBIAN_PACKAGES=(
  ros-core-dev ros-base-dev catkin catkin-lint rosbash ros-message-generation ros-message-runtime
  ros-std-msgs ros-std-srvs ros-geometry-msgs ros-nav-msgs ros-sensor-msgs ros-visualization-msgs
  ros-move-base-msgs ros-actionlib-msgs ros-tf2-msgs ros-map-msgs ros-rosgraph-msgs
  python3-rospy python3-rostest python3-rosbag python3-rosunit python3-roslaunch python3-rosnode
  python3-rostopic python3-rosservice python3-rosparam python3-actionlib python3-actionlib-msgs
  python3-tf2-ros python3-tf2-geometry-msgs python3-geometry-msgs python3-nav-msgs python3-sensor-msgs
  python3-std-srvs python3-visualization-msgs python3-move-base-msgs python3-map-msgs python3-cv-bridge
  python3-numpy python3-scipy python3-opencv python3-yaml python3-pytest python3-venv python3-pip
  rviz xvfb git patch
  # What the underlay (navigation, slam_gmapping, turtlebot3) and pixy_node build against.
  libroscpp-dev pluginlib-dev libactionlib-dev libtf-dev libtf2-ros-dev libtf2-sensor-msgs-dev
  libtf2-geometry-msgs-dev liblaser-geometry-dev libdynamic-reconfigure-config-init-mutex-dev
  python3-dynamic-reconfigure libmessage-filters-dev libangles-dev libbullet-dev libeigen3-dev
  libsdl-image1.2-dev libsdl1.2-dev libyaml-cpp-dev ros-cmake-modules libdiagnostic-updater-dev
  libdiagnostic-msgs-dev libnodelet-dev librosbag-dev libmap-msgs-dev libmove-base-msgs-dev
  libnav-msgs-dev libvisualization-msgs-dev libstd-srvs-dev liburdf-dev libboost-all-dev
  libusb-1.0-0-dev ros-robot-state-publisher joint-state-publisher
)

# The packages of the underlay that the mission runs; catkin builds them and what they need.
UNDERLAY_PACKAGES=(
  amcl map_server move_base global_planner navfn dwa_local_planner base_local_planner
  clear_costmap_recovery rotate_recovery gmapping
  turtlebot3_bringup turtlebot3_navigation turtlebot3_slam
)
# Debian's Boost no longer puts _1 in the global namespace (gmapping relies on it); its
# pluginlib has only class_list_macros.hpp (slam_gmapping's nodelet includes the .h);
# slam_gmapping_replay does not link boost_program_options itself.
UNDERLAY_CMAKE_ARGS=(
  -DCMAKE_BUILD_TYPE=Release -DCATKIN_ENABLE_TESTING=OFF -DPYTHON_EXECUTABLE=/usr/bin/python3
  "-DCMAKE_CXX_FLAGS=-DBOOST_BIND_GLOBAL_PLACEHOLDERS -include boost/bind.hpp -I$TOKEN_UNDERLAY/compat"
  -DCMAKE_CXX_STANDARD_LIBRARIES=-lboost_program_options
)

install_debian() {
  local missing=() pkg
  for pkg in "${DEBIAN_PACKAGES[@]}"; do
    $DRY_RUN || dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed' || missing+=("$pkg")
  done
  $DRY_RUN && missing=("${DEBIAN_PACKAGES[@]}")
  if [ "${#missing[@]}" -eq 0 ]; then
    log "Debian packages: all present"
    return
  fi
  log "Debian packages: installing ${missing[*]}"
  run as_root apt-get update -qq
  run quietly as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# Debian has no xacro: ROS 1's xacro from PyPI, made a catkin package by tools/underlay/xacro.*.
XACRO_VERSION=1.13.3
fetch_xacro() {
  local dest="$TOKEN_UNDERLAY/src/xacro" downloads="$TOKEN_TOOLS/downloads"
  if ! $DRY_RUN && [ -f "$dest/package.xml" ]; then return; fi
  log "sources: xacro $XACRO_VERSION from PyPI"
  run /usr/bin/python3 -m pip download -q --disable-pip-version-check --no-deps --no-binary :all: \
    -d "$downloads" "xacro==$XACRO_VERSION"
  run mkdir -p "$dest"
  run tar -xzf "$downloads/xacro-$XACRO_VERSION.tar.gz" -C "$dest" --strip-components 1
  # Named apart so that catkin does not take tools/underlay for a package of this workspace.
  run cp "$ROOT/tools/underlay/xacro.package.xml" "$dest/package.xml"
  run cp "$ROOT/tools/underlay/xacro.CMakeLists.txt" "$dest/CMakeLists.txt"
}

build_underlay() {
  local stamp="$TOKEN_UNDERLAY/.built" want
  want="$(cat "$ROOT/underlay.rosinstall" "$ROOT"/tools/underlay/*
           echo "xacro $XACRO_VERSION ${UNDERLAY_PACKAGES[*]} ${UNDERLAY_CMAKE_ARGS[*]}")"
  if ! $DRY_RUN && [ -f "$TOKEN_UNDERLAY/devel/setup.bash" ] && [ "$(cat "$stamp" 2>/dev/null)" = "$want" ]; then
    log "underlay: built at the pinned commits ($TOKEN_UNDERLAY)"
    return
  fi
  log "underlay: building navigation, slam_gmapping and turtlebot3 in $TOKEN_UNDERLAY (about 5 minutes at -j2)"
  fetch_sources "$ROOT/underlay.rosinstall" "$TOKEN_UNDERLAY/src"
  fetch_xacro
  run mkdir -p "$TOKEN_UNDERLAY/compat/pluginlib"
  $DRY_RUN || echo '#include <pluginlib/class_list_macros.hpp>' >"$TOKEN_UNDERLAY/compat/pluginlib/class_list_macros.h"
  catkin_build "$TOKEN_UNDERLAY" "$TOKEN_UNDERLAY/build.log" --only-pkg-with-deps "${UNDERLAY_PACKAGES[@]}" -j2 \
    "${UNDERLAY_CMAKE_ARGS[@]}"
  $DRY_RUN || echo "$want" >"$stamp"
}

# A clone outside a catkin workspace: .ws/src holds a link to it and the robot-side sources.
link_workspace_src() {
  [ "$TOKEN_WS_SRC" = "$TOKEN_TOOLS/src" ] || return 0
  run mkdir -p "$TOKEN_WS_SRC"
  [ -L "$TOKEN_WS_SRC/token_mission" ] || run ln -sfn "$ROOT" "$TOKEN_WS_SRC/token_mission"
}

rosdep_setup() {
  run as_root apt-get install -y -qq python3-rosdep python3-pip python3-venv git patch
  if todo [ -e /etc/ros/rosdep/sources.list.d/20-default.list ]; then run as_root rosdep init; fi
  if [ "$ROLE" = robot ] && todo [ -e /etc/ros/rosdep/sources.list.d/30-ubiquity.list ]; then
    # raspicam_node's libraspberrypi0/libraspberrypi-dev keys live in Ubiquity's list.
    run as_root sh -c 'echo "yaml https://raw.githubusercontent.com/UbiquityRobotics/rosdep/master/raspberry-pi.yaml" >/etc/ros/rosdep/sources.list.d/30-ubiquity.list'
  fi
  # Noetic is end-of-life (2025-05-31): without this flag rosdep knows none of its keys.
  run rosdep update --include-eol-distros
}

# This repository's packages, without the robot-only token_bringup.
remote_packages() {
  find -H "$ROOT" -mindepth 2 -maxdepth 2 -name package.xml -not -path "$ROOT/.ws/*" -not -path "$ROOT/token_bringup/*" \
    -printf '%h\n' | sort
}

install_remote() {
  rosdep_setup
  # shellcheck disable=SC2046
  run rosdep install --from-paths $(remote_packages) --ignore-src --rosdistro noetic -y
}

install_robot() {
  run as_root apt-get install -y -qq libusb-1.0-0-dev
  fetch_sources "$ROOT/.rosinstall" "$TOKEN_WS_SRC"
  prepare_pixy_ros "$TOKEN_WS_SRC/pixy_ros"
  rosdep_setup
  run rosdep install --from-paths "$ROOT/token_bringup" "$ROOT/pixy_msgs" "$TOKEN_WS_SRC/pixy_ros" \
    "$TOKEN_WS_SRC/raspicam_node" "$TOKEN_WS_SRC/hls_lfcd_lds_driver" --ignore-src --rosdistro noetic -y
  log "udev: the Pixy (pixy.rules) and the OpenCR and LDS-01 (99-turtlebot3-cdc.rules)"
  run as_root install -m 644 "$TOKEN_WS_SRC/pixy_ros/pixy_node/libpixyusb/linux/pixy.rules" /etc/udev/rules.d/pixy.rules
  run as_root install -m 644 /opt/ros/noetic/share/turtlebot3_bringup/99-turtlebot3-cdc.rules /etc/udev/rules.d/
  run as_root udevadm control --reload-rules
  run as_root udevadm trigger
}

setup_venv() {
  local req="$ROOT/tools/requirements.txt" stamp="$TOKEN_VENV/.requirements"
  if todo [ -x "$TOKEN_VENV/bin/python" ]; then
    log "venv: creating $TOKEN_VENV"
    run /usr/bin/python3 -m venv --system-site-packages "$TOKEN_VENV"
  fi
  if $DRY_RUN || ! cmp -s "$req" "$stamp"; then
    log "venv: installing tools/requirements.txt"
    run "$TOKEN_VENV/bin/python" -m pip install -q --disable-pip-version-check -r "$req"
    run cp "$req" "$stamp"
  fi
}

# catkin_make ARGS in workspace WS, its output into LOG; on failure the log's tail, and exit.
catkin_build() {
  local ws="$1" build_log="$2"
  shift 2
  if $DRY_RUN; then run catkin_make -C "$ws" "$@"; return; fi
  mkdir -p "$TOKEN_TOOLS"
  # One build at a time: several shells (or test runs) may share these workspaces.
  (cd "$ws" && flock "$TOKEN_TOOLS/build.lock" catkin_make "$@" >"$build_log" 2>&1) ||
    { tail -40 "$build_log"; log "build failed, full log: $build_log"; exit 1; }
}

# catkin_make of the workspace, on top of what is sourced (the underlay, or /opt/ros/noetic).
build_workspace() {
  local args=(-DPYTHON_EXECUTABLE=/usr/bin/python3)
  # The Raspberry Pi has 1 GB: raspicam_node's build runs out of memory with more jobs.
  if [ "$ROLE" = robot ]; then args+=(--only-pkg-with-deps token_bringup -j1); else args+=(-DCATKIN_ENABLE_TESTING=ON); fi
  log "catkin_make in $TOKEN_WS"
  catkin_build "$TOKEN_WS" "$TOKEN_TOOLS/build.log" "${args[@]}"
}

source_ros() {
  # ROS's setup scripts read unset variables.
  set +u
  # shellcheck disable=SC1090,SC1091
  if [ -n "${1:-}" ]; then source "$1"; fi
  set -u
}

link_workspace_src
case "$SYSTEM" in
  debian-12)
    ROLE="${ROLE:-sim}"
    [ "$ROLE" = sim ] || { log "Debian 12 has the sim role only (the robot and its remote PC run Ubuntu 20.04)"; exit 2; }
    install_debian
    build_underlay
    $DRY_RUN || source_ros "$TOKEN_UNDERLAY/devel/setup.bash"
    # raspicam_node needs the Raspberry Pi's own libraries: it builds on the robot only.
    fetch_sources "$ROOT/.rosinstall" "$TOKEN_WS_SRC" hls_lfcd_lds_driver pixy_ros
    prepare_pixy_ros "$TOKEN_WS_SRC/pixy_ros"
    ;;
  ubuntu-20.04)
    ROLE="${ROLE:-remote}"
    $DRY_RUN || source_ros /opt/ros/noetic/setup.bash
    case "$ROLE" in
      remote) install_remote ;;
      robot) install_robot ;;
      *) log "Ubuntu 20.04 roles: remote (the remote PC) or robot (the TurtleBot)"; exit 2 ;;
    esac
    ;;
  *) log "unsupported system $SYSTEM: expected debian-12 or ubuntu-20.04"; exit 1 ;;
esac
[ "$ROLE" = robot ] || setup_venv
build_workspace
log "ready ($SYSTEM, role $ROLE): source tools/env.sh to use the workspace"
