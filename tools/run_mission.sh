#!/usr/bin/env bash
# Sets up the workspace, then runs the mission in the simulator, headless:
# phase 1 (map the labyrinth, find every token), then phase 2 on phase 1's map and
# tokens from a random start pose (localize, visit every token, Finished), then
# the mission report (map with true and found tokens and both phases' paths).
#   bash tools/run_mission.sh [--world lab] [--seed 0] [--speed 6] [--rviz] [--debug] [--out DIR]
# (token_mission/scripts/run_mission --help lists every option.)
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
case "${1:-}" in -h|--help) sed -n '2,7p' "$0"; exit 0 ;; esac
bash "$ROOT/tools/setup.sh"
set +u
# shellcheck disable=SC1091
source "$ROOT/tools/env.sh"
set -u
exec python3 "$ROOT/token_mission/scripts/run_mission" "$@"
