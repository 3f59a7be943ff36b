# Shared by scripts/test, scripts/demo and the other scripts: environment and build steps.
# Source it; it does nothing by itself.

TMRRT_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# Debian's catkin needs the system python3 (with catkin_pkg), not a pyenv one earlier on PATH.
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:${PATH}"
JOBS="${JOBS:-$(nproc 2>/dev/null || echo 2)}"

say() { printf '[%s] %s\n' "$(basename "$0")" "$*"; }

# tmrrt_build <build-dir> [cmake args...]: configure and build (all targets, or $TMRRT_TARGETS).
tmrrt_build() {
  local dir="$1"; shift
  say "configuring into ${dir#"$TMRRT_ROOT"/}"
  cmake -S "$TMRRT_ROOT" -B "$dir" -DPYTHON_EXECUTABLE=/usr/bin/python3 "$@" >"$dir.configure.log" 2>&1 || {
    cat "$dir.configure.log"; say "configure failed (log: $dir.configure.log)"; return 1; }
  say "building with $JOBS jobs${TMRRT_TARGETS:+ (targets: $TMRRT_TARGETS)}"
  local targets=()
  for t in ${TMRRT_TARGETS:-}; do targets+=(--target "$t"); done
  cmake --build "$dir" -j "$JOBS" "${targets[@]}" >"$dir.build.log" 2>&1 || {
    grep -E 'error|Error' -A3 "$dir.build.log" | head -n 60; say "build failed (log: $dir.build.log)"; return 1; }
  if grep -q 'warning:' "$dir.build.log"; then
    say "compiler warnings (log: $dir.build.log):"; grep 'warning:' "$dir.build.log" | sort -u | head -n 20
  fi
}

# ROS environment of a build tree (devel space), with /usr/share on ROS_PACKAGE_PATH for nodelet & co.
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
