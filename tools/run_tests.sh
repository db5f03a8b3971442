#!/usr/bin/env bash
# Sets up and builds the workspace, then runs every check:
#   vermin      the code runs on the robot's remote PC (Python 3.8)
#   catkin_lint the packages follow catkin's rules
#   pytest      unit tests of the plain-Python algorithms, no ROS master; */test/workspace:
#               upstream drivers built against this workspace
#   rostest     every */test/*.test: nodes against bag replays and the simulator
# Exits non-zero when anything fails; the last line counts the test cases.
set -uo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$ROOT/tools/setup.sh" || exit 1
# ROS's own profile scripts read unset variables.
set +u
# shellcheck disable=SC1091
source "$ROOT/tools/env.sh"
set -u
cd "$ROOT"

# Test results and ROS logs of this run only, away from the user's ~/.ros.
export ROS_HOME="$ROOT/.ws/ros_home"
RESULTS="$ROS_HOME/test_results"
rm -rf "$RESULTS"
mkdir -p "$RESULTS"

failed_steps=()
step() {
  local name="$1"; shift
  printf '\n=== %s\n' "$name"
  "$@" || failed_steps+=("$name")
}

python_files() {
  # Sources ending in .py, and node scripts that are Python by their shebang.
  git ls-files --cached --others --exclude-standard -- '*.py' '*/scripts/*' '*/nodes/*' |
    while read -r f; do
      [ -f "$f" ] || continue
      case "$f" in *.py) echo "$f" ;; *) head -1 "$f" | grep -q python && echo "$f" ;; esac
    done
}

packages() { find . -name package.xml -not -path './.ws/*' -printf '%h\n' | sort; }

run_rostests() {
  local status=0 test_file log
  while read -r test_file; do
    log="$ROS_HOME/$(echo "${test_file#./}" | tr / _).log"
    printf -- '--- rostest %s\n' "$test_file"
    # Not --text: with it rostest exits 0 even when a test fails.
    if ! rostest "$test_file" </dev/null >"$log" 2>&1; then
      status=1
      grep -E 'FAIL|ERROR|Error|Traceback|RESULT' "$log" | head -20
      printf '    full output: %s\n' "$log"
    fi
  done < <(find . -path ./.ws -prune -o -path '*/test/*.test' -print | sort)
  return $status
}

step "vermin (Python 3.8)" bash -c "$(declare -f python_files); python_files | xargs vermin --target=3.8- --violations --no-tips --eval-annotations"
step "catkin_lint" bash -c "$(declare -f packages); packages | xargs catkin_lint -W2"
run_unit_tests() {
  # One pytest per folder: packages may hold test modules of the same name.
  local status=0 dir
  for dir in $(ls -d */test/unit test/unit */test/workspace test/workspace 2>/dev/null); do
    printf -- '--- pytest %s\n' "$dir"
    python3 -m pytest -q -p no:cacheprovider --junitxml="$RESULTS/pytest-$(echo "$dir" | tr / _).xml" "$dir" ||
      status=1
  done
  return $status
}

step "pytest" run_unit_tests
step "rostest" run_rostests

python3 "$ROOT/tools/count_results.py" "$RESULTS"
counted=$?
if [ "${#failed_steps[@]}" -ne 0 ]; then
  printf 'failed: %s\n' "${failed_steps[*]}"
  exit 1
fi
exit $counted
