# Where this checkout's catkin workspace is; sourced by setup.sh and env.sh so both agree.
# A clone inside a catkin workspace's src/ (the README's ~/catkin_ws/src/token_mission)
# builds that workspace, with whatever the .rosinstall put beside it. Any other clone
# builds .ws/ inside itself (ignored by git), whose src/ links back to the clone.
# The venv, the Debian underlay and test logs are always in the clone's .ws/.
TOKEN_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
TOKEN_TOOLS="$TOKEN_ROOT/.ws"
if [ "$(basename "$(dirname "$TOKEN_ROOT")")" = src ]; then
  TOKEN_WS_SRC="$(dirname "$TOKEN_ROOT")"
  TOKEN_WS="$(dirname "$TOKEN_WS_SRC")"
else
  TOKEN_WS="$TOKEN_ROOT/.ws"
  TOKEN_WS_SRC="$TOKEN_WS/src"
fi
TOKEN_UNDERLAY="$TOKEN_TOOLS/underlay"
TOKEN_VENV="$TOKEN_TOOLS/venv"
