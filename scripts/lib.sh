# Shared by scripts/test, scripts/demo and the other scripts: environment and build steps.
# Source it; it does nothing by itself.

TMRRT_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# Debian's catkin needs the system python3 (with catkin_pkg), not a pyenv one earlier on PATH.
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:${PATH}"
JOBS="${JOBS:-$(nproc 2>/dev/null || echo 2)}"
# The build tree the benchmark scripts build and run (TMRRT_BUILD overrides build/).
TMRRT_BUILD="${TMRRT_BUILD:-$TMRRT_ROOT/build}"

say() { printf '[%s] %s\n' "$(basename "$0")" "$*"; }

# tmrrt_build <build-dir> [cmake args...]: configure and build (all targets, or $TMRRT_TARGETS).
# The install prefix is <build-dir>/.install, where test/install installs and checks the package
# (hidden: roslaunch searches the source tree for launch files and skips hidden folders).
tmrrt_build() {
  local dir="$1"; shift
  say "configuring into ${dir#"$TMRRT_ROOT"/}"
  cmake -S "$TMRRT_ROOT" -B "$dir" -DPYTHON_EXECUTABLE=/usr/bin/python3 \
    -DCMAKE_INSTALL_PREFIX="$dir/.install" "$@" \
    >"$dir.configure.log" 2>&1 || {
    cat "$dir.configure.log"; say "configure failed (log: $dir.configure.log)"; return 1; }
  say "building with $JOBS jobs${TMRRT_TARGETS:+ (targets: $TMRRT_TARGETS)}"
  local targets=()
  for t in ${TMRRT_TARGETS:-}; do targets+=(--target "$t"); done
  cmake --build "$dir" -j "$JOBS" "${targets[@]}" >"$dir.build.log" 2>&1 || {
    grep -E 'error|Error' -A3 "$dir.build.log" | head -n 60
    say "build failed (log: $dir.build.log)"; return 1; }
  if grep -q 'warning:' "$dir.build.log"; then
    say "compiler warnings (log: $dir.build.log):"
    grep 'warning:' "$dir.build.log" | sort -u | head -n 20
  fi
}

# ROS environment of a build tree (devel space), /usr/share on ROS_PACKAGE_PATH for nodelet & co.
tmrrt_ros_env() {
  local dir="$1"
  if [ -f "$dir/devel/setup.bash" ]; then
    set +u
    # shellcheck disable=SC1091
    source "$dir/devel/setup.bash"
    set -u
    export ROS_PACKAGE_PATH="${ROS_PACKAGE_PATH:+$ROS_PACKAGE_PATH:}/usr/share"
  fi
}

# tmrrt_run_start: notes the start time and load of a benchmark run (for tmrrt_run_record).
tmrrt_run_start() {
  TMRRT_RUN_STARTED="$(date -u +%FT%TZ)"
  TMRRT_RUN_LOAD="$(cut -d' ' -f1-3 /proc/loadavg)"
}

# tmrrt_run_record <file> <command>: the record that opens a page of doc/results/ (JSON): the
# command, the commit ("+changes" when the tree differs from it), the machine, start, end, load.
tmrrt_run_record() {
  local commit
  commit="$(git -C "$TMRRT_ROOT" rev-parse --short HEAD 2>/dev/null || echo unknown)"
  git -C "$TMRRT_ROOT" diff --quiet HEAD -- . ':(exclude)doc/results' 2>/dev/null ||
    commit="$commit+changes"
  local cpu
  cpu="$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
  /usr/bin/python3 - "$1" "$2" "$commit" "$(uname -srm), $(nproc) cores, $cpu" \
    "${TMRRT_RUN_STARTED:-?}" "$(date -u +%FT%TZ)" "${TMRRT_RUN_LOAD:-?}" <<'PY'
import json, sys
keys = ["command", "commit", "machine", "started", "finished", "load"]
with open(sys.argv[1], "w") as f:
    json.dump(dict(zip(keys, sys.argv[2:])), f, indent=1)
    f.write("\n")
PY
}
