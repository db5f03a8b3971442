# Upstream sources named in rosinstall files: fetched at their pinned commits and prepared to
# build against this workspace. Sourced by setup.sh; run on its own for one step:
#   bash tools/sources.sh fetch ROSINSTALL DEST [NAME ...]   (only those entries; default all)
#   bash tools/sources.sh prepare-pixy-ros PIXY_ROS_DIR
# TOKEN_UPSTREAM: the folder of offline tarballs (default ../shared/upstream beside the clone).
_sources_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
UPSTREAM="${TOKEN_UPSTREAM:-$_sources_root/../shared/upstream}"
if [ -d "$UPSTREAM" ]; then UPSTREAM="$(cd "$UPSTREAM" && pwd)"; fi
PIXY_NODE_PATCH="$_sources_root/token_bringup/patches/pixy_node.patch"
DRY_RUN="${DRY_RUN:-false}"

log() { printf '[setup] %s\n' "$*"; }
# Every command that changes the machine goes through run, so --dry-run can print it.
run() {
  if $DRY_RUN; then printf '+ %s\n' "$*"; else "$@"; fi
}

# "local-name uri version" for each entry of a rosinstall file.
rosinstall_entries() {
  /usr/bin/python3 -c '
import sys, yaml
for entry in yaml.safe_load(open(sys.argv[1])) or []:
    (kind, spec), = entry.items()
    print(spec["local-name"], spec["uri"], spec["version"])' "$1"
}

# Puts the sources of a rosinstall file into DEST/local-name at their pinned versions: from
# the offline tarball when there is one of that commit, else by cloning. Folders already
# there are left alone. Names after DEST: only those entries.
fetch_sources() {
  local file="$1" dest="$2" name uri version tarball
  shift 2
  while read -r name uri version; do
    if [ $# -gt 0 ]; then case " $* " in *" $name "*) ;; *) continue ;; esac; fi
    if ! $DRY_RUN && [ -d "$dest/$name" ]; then continue; fi
    tarball="$UPSTREAM/$name-$version.tar.gz"
    run mkdir -p "$dest"
    if [ -f "$tarball" ]; then
      log "sources: $name at ${version:0:7} from $tarball"
      run tar -xzf "$tarball" -C "$dest"
    else
      log "sources: $name at ${version:0:7} from $uri"
      run git clone -q "$uri" "$dest/$name"
      run git -C "$dest/$name" checkout -q "$version"
    fi
  done < <(rosinstall_entries "$file")
}

# pixy_ros as this workspace builds it: its own pixy_msgs ignored (ours defines the same
# messages), pixy_node patched so that it builds (token_bringup/patches/pixy_node.patch).
prepare_pixy_ros() {
  local pixy="$1"
  run touch "$pixy/pixy_msgs/CATKIN_IGNORE"
  if $DRY_RUN || ! patch -p1 -d "$pixy" --dry-run --reverse --force -s <"$PIXY_NODE_PATCH" >/dev/null 2>&1; then
    log "pixy_ros: applying $PIXY_NODE_PATCH"
    if $DRY_RUN; then run patch -p1 -d "$pixy" -i "$PIXY_NODE_PATCH"; else patch -p1 -d "$pixy" -s <"$PIXY_NODE_PATCH"; fi
  fi
}

if [ "${BASH_SOURCE[0]}" = "$0" ]; then
  set -euo pipefail
  case "${1:-}" in
    fetch) shift; fetch_sources "$@" ;;
    prepare-pixy-ros) prepare_pixy_ros "$2" ;;
    *) sed -n '2,5p' "$0"; exit 2 ;;
  esac
fi
