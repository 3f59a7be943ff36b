#!/usr/bin/env bash
# The install space works on its own: installs the build tree (cmake --install, into its
# CMAKE_INSTALL_PREFIX, which must lie in the build tree: scripts/test configures <build>/.install;
# removed again at the end), then, in an environment with nothing but that prefix sourced,
#   1. rospack finds tmrrt_exploration, its launch files, maps and both plugin descriptions there;
#   2. builds test/install/external_strategy (a strategy plugin of another catkin package) against
#      the installed headers and libraries;
#   3. runs sim_exploration.launch with that strategy on map_a until the pipeline reports done,
#      and checks the result file.
# Usage: install_test.sh --build-dir DIR [--timeout S]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="" timeout_s=400
while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) build="$2"; shift 2 ;;
    --timeout) timeout_s="$2"; shift 2 ;;
    *) echo "install_test.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[ -n "$build" ] || { echo "install_test.sh: --build-dir is required" >&2; exit 2; }
fail() { echo "install_test.sh: FAILED: $*" >&2; exit 1; }

prefix="$(sed -n 's/^CMAKE_INSTALL_PREFIX:PATH=//p' "$build/CMakeCache.txt")"
[ -n "$prefix" ] || fail "no CMAKE_INSTALL_PREFIX in $build/CMakeCache.txt"
build_abs="$(cd "$build" && pwd)"
if [[ ! "$prefix" =~ ^"$build_abs"/\.[A-Za-z0-9_-]+$ ]]; then
  echo "install_test.sh: SKIPPED: the install prefix $prefix is not a hidden folder of the" \
    "build tree (scripts/test configures <build>/.install)"
  exit 0
fi
tmp="$(mktemp -d)"
# The installed copy goes again: in the source tree it would be a second tmrrt_exploration.
trap 'rm -rf "$tmp" "$prefix"' EXIT
cmake --install "$build" >"$build/install_test.install.log" 2>&1 ||
  { tail -n 20 "$build/install_test.install.log"; fail "cmake --install"; }
[ -f "$prefix/setup.bash" ] || fail "no $prefix/setup.bash"

# A clean environment: only the install prefix (and, through it, /usr's ROS) is sourced.
run() {
  env -i HOME="$tmp" PATH=/usr/bin:/bin ROS_HOME="$tmp/ros_home" ROS_LOG_DIR="$tmp/log" \
    PREFIX="$prefix" WS="$tmp/ws" bash -c "set -eo pipefail; source \"\$PREFIX/setup.bash\"; $1"
}

share="$(run 'rospack find tmrrt_exploration')"
[ "$share" = "$prefix/share/tmrrt_exploration" ] || fail "rospack finds '$share', not the prefix"
for f in launch/sim_exploration.launch launch/exploration.launch config/sim.yaml maps/map_a.yaml \
  plugins/nodelet_plugins.xml plugins/strategy_plugins.xml package.xml; do
  [ -f "$share/$f" ] || fail "$f is not installed"
done
run 'rospack plugins --attrib=plugin nodelet' | grep -q "^tmrrt_exploration $share/plugins/" ||
  fail "nodelet does not list the installed nodelet plugins"
for node in tmrrt_assigner_node tmrrt_sim_node; do
  [ -x "$prefix/lib/tmrrt_exploration/$node" ] || fail "$node is not installed"
done
echo "install_test.sh: install space at $prefix resolves"

mkdir -p "$tmp/ws/src"
cp -r "$here/external_strategy" "$tmp/ws/src/"
run 'cmake -S "$WS/src/external_strategy" -B "$WS/build" -DPYTHON_EXECUTABLE=/usr/bin/python3 \
       -DCATKIN_DEVEL_PREFIX="$WS/devel" && cmake --build "$WS/build"' \
  >"$build/install_test.external.log" 2>&1 ||
  { tail -n 30 "$build/install_test.external.log"; fail "building external_strategy"; }
if grep -q 'warning:' "$build/install_test.external.log"; then
  grep 'warning:' "$build/install_test.external.log" | head; fail "warnings in external_strategy"
fi
echo "install_test.sh: external_strategy built against the install space"

port="$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0))
print(s.getsockname()[1])')"
result="$tmp/run.json"
run "source \"\$WS/devel/setup.bash\"
     export ROS_MASTER_URI=http://127.0.0.1:$port ROS_IP=127.0.0.1
     rospack plugins --attrib=plugin tmrrt_exploration | grep -q '^external_strategy '
     timeout $timeout_s roslaunch tmrrt_exploration sim_exploration.launch robots:=2 map:=map_a \
       strategy:=external_strategy/nearest speed:=4 time_limit:=900 shutdown_on_done:=true \
       result_file:=$result" >"$build/install_test.launch.log" 2>&1 ||
  { tail -n 40 "$build/install_test.launch.log"; fail "the exploration through the launch file"; }
[ -s "$result" ] || { tail -n 40 "$build/install_test.launch.log"; fail "no result file"; }
/usr/bin/python3 - "$result" <<'PY' || fail "the exploration did not finish"
import json, sys
doc = json.load(open(sys.argv[1]))
run = doc["runs"][0]
print(f"install_test.sh: coverage {run['coverage']:.4f}, done at {run['done_s']} s")
sys.exit(0 if run["coverage"] >= 0.9 and run["done_s"] is not None else 1)
PY
echo "install_test.sh: PASSED"
