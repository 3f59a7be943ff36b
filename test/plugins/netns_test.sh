#!/usr/bin/env bash
# ROS traffic across a real network: two network namespaces of this machine joined by a veth pair.
#
#   netns_test.sh [--build-dir DIR] [--server-cmd CMD] [--client-cmd CMD] [--timeout S]
#
# Namespace A (10.200.1.1/24) runs roscore and the server command; namespace B (10.200.1.2/24)
# runs the client command, whose exit status is the test's. Both see
# ROS_MASTER_URI=http://10.200.1.1:11311 and their own ROS_IP, so every ROS connection (master
# XML-RPC and the TCPROS data) goes through the veth pair; the script also checks that bytes
# arrived on B's interface. The defaults publish std_msgs/String on /chatter in A and wait for 3
# messages in B (later: the simulator node in A, the pipeline in B).
#
# Needs root and iproute2 netns support; otherwise it prints SKIPPED and exits 0. Everything it
# creates (namespaces, veth, processes, temp dir) is removed on exit, also on failure or Ctrl-C.
set -euo pipefail
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:${PATH}"

build_dir=""
server_cmd="rostopic pub -r 10 /chatter std_msgs/String 'data: across the veth'"
client_cmd="timeout 20 rostopic echo -n 3 /chatter | tee \"\$TMRRT_NETNS_TMP/echo.txt\" && grep -q 'across the veth' \"\$TMRRT_NETNS_TMP/echo.txt\""
time_limit=60
while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) build_dir="$2"; shift 2 ;;
    --server-cmd) server_cmd="$2"; shift 2 ;;
    --client-cmd) client_cmd="$2"; shift 2 ;;
    --timeout) time_limit="$2"; shift 2 ;;
    *) echo "usage: $0 [--build-dir DIR] [--server-cmd CMD] [--client-cmd CMD] [--timeout S]" >&2
       exit 2 ;;
  esac
done

say() { printf '[netns_test] %s\n' "$*"; }
skip() { say "SKIPPED: $*"; exit 0; }

[ "$(id -u)" -eq 0 ] || skip "needs root (network namespaces)"
command -v ip >/dev/null || skip "iproute2 'ip' not found"
command -v roscore >/dev/null || skip "roscore not found"

id="$$"
ns_a="tmrrt_a_${id}"
ns_b="tmrrt_b_${id}"
veth_a="tmrva${id}"   # interface names are limited to 15 characters
veth_b="tmrvb${id}"
ip_a="10.200.1.1"
ip_b="10.200.1.2"
tmp="$(mktemp -d /tmp/tmrrt_netns.XXXXXX)"
export TMRRT_NETNS_TMP="$tmp"
pids=()

cleanup() {
  local rc=$?
  for pid in "${pids[@]:-}"; do
    [ -n "$pid" ] && kill -TERM -- "-$pid" 2>/dev/null || true
  done
  sleep 0.5
  for pid in "${pids[@]:-}"; do
    [ -n "$pid" ] && kill -KILL -- "-$pid" 2>/dev/null || true
  done
  ip netns delete "$ns_a" 2>/dev/null || true
  ip netns delete "$ns_b" 2>/dev/null || true   # deleting a namespace removes its veth end
  rm -rf "$tmp"
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

if ! ip netns add "$ns_a" 2>"$tmp/err"; then
  skip "network namespaces unavailable: $(cat "$tmp/err")"
fi
ip netns add "$ns_b"
ip link add "$veth_a" type veth peer name "$veth_b"
ip link set "$veth_a" netns "$ns_a"
ip link set "$veth_b" netns "$ns_b"
ip -n "$ns_a" addr add "$ip_a/24" dev "$veth_a"
ip -n "$ns_b" addr add "$ip_b/24" dev "$veth_b"
for ns in "$ns_a" "$ns_b"; do ip -n "$ns" link set lo up; done
ip -n "$ns_a" link set "$veth_a" up
ip -n "$ns_b" link set "$veth_b" up
say "namespaces $ns_a ($ip_a) <-> $ns_b ($ip_b) over $veth_a/$veth_b"

# in_ns <ns> <ros_ip> <cmd>: the command in a namespace, with the ROS environment of the build.
in_ns() {
  local ns="$1" rosip="$2" cmd="$3"
  local setup=""
  if [ -n "$build_dir" ] && [ -f "$build_dir/devel/setup.bash" ]; then
    setup="source '$build_dir/devel/setup.bash' &&"
  fi
  ip netns exec "$ns" env ROS_MASTER_URI="http://$ip_a:11311" ROS_IP="$rosip" \
    ROS_HOSTNAME="$rosip" ROS_HOME="$tmp/ros_home_$ns" ROS_LOG_DIR="$tmp/log_$ns" \
    bash -c "$setup $cmd"
}

# Background jobs in their own process group (setsid) so cleanup can end the whole tree.
setsid bash -c "$(declare -f in_ns); ip_a=$ip_a tmp=$tmp build_dir='$build_dir'; \
  in_ns $ns_a $ip_a 'roscore -p 11311'" >"$tmp/roscore.log" 2>&1 &
pids+=("$!")
for _ in $(seq 1 100); do
  in_ns "$ns_b" "$ip_b" "rosparam get /run_id" >/dev/null 2>&1 && break
  sleep 0.2
done
in_ns "$ns_b" "$ip_b" "rosparam get /run_id" >/dev/null 2>&1 ||
  { say "FAILED: master at http://$ip_a:11311 not reachable from $ns_b"; cat "$tmp/roscore.log"; exit 1; }
say "roscore in $ns_a reachable from $ns_b"

rx_before="$(ip netns exec "$ns_b" cat "/sys/class/net/$veth_b/statistics/rx_bytes")"
setsid bash -c "$(declare -f in_ns); ip_a=$ip_a tmp=$tmp build_dir='$build_dir'; \
  in_ns $ns_a $ip_a \"$(printf '%s' "$server_cmd" | sed 's/"/\\"/g')\"" >"$tmp/server.log" 2>&1 &
pids+=("$!")

say "client in $ns_b: $client_cmd"
set +e
timeout "$time_limit" bash -c "$(declare -f in_ns); ip_a=$ip_a tmp=$tmp build_dir='$build_dir'; \
  in_ns $ns_b $ip_b \"$(printf '%s' "$client_cmd" | sed 's/"/\\"/g')\""
rc=$?
set -e
rx_after="$(ip netns exec "$ns_b" cat "/sys/class/net/$veth_b/statistics/rx_bytes")"
say "$veth_b received $((rx_after - rx_before)) bytes during the run"
if [ "$rc" -ne 0 ]; then
  say "FAILED: client exited with $rc; server log:"
  tail -n 20 "$tmp/server.log"
  exit 1
fi
if [ $((rx_after - rx_before)) -le 0 ]; then
  say "FAILED: nothing arrived over the veth"
  exit 1
fi
say "PASSED: ROS traffic crossed the veth pair"
