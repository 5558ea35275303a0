#!/usr/bin/env bash
# issue 10's test of `skyweave agent`: two network namespaces joined by a veth pair (10.77.0.1/24 and 10.77.0.2/24),
# a paced `skyweave run` of two vehicles without missions in namespace A as the flight controllers (ground-station TCP
# ports 5760 and 5770 on every address of A), and one `skyweave agent` per namespace flying the two-MAV
# takeoff-loiter-land: MAV 1 messages MAV 2 over the veth while it loiters, MAV 2 waits for that message. Checks: both
# missions complete, each agent's events.csv has the same event order as the fully emulated run of the same missions
# (two-mav-emulated.yaml), and MAV 2's packets.csv has MAV 1's packets, received from 10.77.0.1.
# Needs root and `ip netns`; exits 77 (skipped) without them. Cleans up namespaces and processes whatever happens.
# Usage: agent_netns_test.sh SKYWEAVE_BIN SOURCE_DIR
set -u
bin=$1
src=$2
here="$src/tests/integration/agent"
. "$here/agent_test_lib.sh"

[ "$(id -u)" -eq 0 ] || skip "needs root for ip netns"
command -v ip >/dev/null || skip "no ip command (iproute2)"

tag="sw$$$RANDOM"
tag=${tag:0:11}  # interface names are at most 15 characters: tag + "va"
ns_a="${tag}a"
ns_b="${tag}b"
tmp=$(mktemp -d)
pids=()
cleanup() {
  stop_all "${pids[@]}"
  ip netns del "$ns_a" 2>/dev/null
  ip netns del "$ns_b" 2>/dev/null
  if [ "${failures:-1}" -eq 0 ]; then rm -rf "$tmp"; else echo "logs kept in $tmp"; fi
}
trap cleanup EXIT
failures=0

ip netns add "$ns_a" 2>/dev/null || skip "ip netns add failed (no permission to create network namespaces?)"
ip netns exec "$ns_a" true 2>/dev/null || skip "ip netns exec does not work here (no permission to enter namespaces?)"
ip netns add "$ns_b" || fail_now "ip netns add $ns_b"
ip link add "${tag}va" type veth peer name "${tag}vb" || fail_now "cannot create a veth pair"
ip link set "${tag}va" netns "$ns_a" && ip link set "${tag}vb" netns "$ns_b" || fail_now "cannot move the veth ends"
ip -n "$ns_a" addr add 10.77.0.1/24 brd + dev "${tag}va" && ip -n "$ns_a" link set "${tag}va" up &&
  ip -n "$ns_a" link set lo up || fail_now "cannot configure $ns_a"
ip -n "$ns_b" addr add 10.77.0.2/24 brd + dev "${tag}vb" && ip -n "$ns_b" link set "${tag}vb" up &&
  ip -n "$ns_b" link set lo up || fail_now "cannot configure $ns_b"

# the flight controllers, in A, listening on every address of A
ip netns exec "$ns_a" "$bin" run "$here/two-mav-fcs.yaml" --speed 1 --gcs-bind 0.0.0.0 --out "$tmp/fcs" --quiet \
  --no-tlog >"$tmp/fcs.log" 2>&1 &
pids+=($!)

common=(--mission takeoff-loiter-land --param altitude_m=3 --param east_m=2 --param loiter_s=4)
ip netns exec "$ns_b" "$bin" agent "${common[@]}" --param wait_for_message=true --param notify=0 --id 2 \
  --fc tcp:10.77.0.1:5770 --net udp:10.77.0.2:14600 --log "$tmp/a2" >"$tmp/a2.log" 2>&1 &
pid2=$!
pids+=($pid2)
ip netns exec "$ns_a" "$bin" agent "${common[@]}" --param notify=2 --id 1 \
  --fc tcp:127.0.0.1:5760 --net udp:10.77.0.1:14600 --log "$tmp/a1" >"$tmp/a1.log" 2>&1 &
pid1=$!
pids+=($pid1)

wait_for_exit "$pid1" 120 || fail "agent 1 did not finish within 120 s"
rc1=$waited_rc
wait_for_exit "$pid2" 60 || fail "agent 2 did not finish within 60 s of agent 1"
rc2=$waited_rc
[ "$rc1" = 0 ] || fail "agent 1 exited $rc1: $(cat "$tmp/a1.log")"
[ "$rc2" = 0 ] || fail "agent 2 exited $rc2: $(cat "$tmp/a2.log")"

"$bin" run "$here/two-mav-emulated.yaml" --out "$tmp/emu" --quiet --no-tlog >"$tmp/emu.log" 2>&1 ||
  fail_now "the emulated reference run failed: $(cat "$tmp/emu.log")"

for id in 1 2; do
  expect_in_file "\"outcome\": \"completed\"" "$tmp/a$id/summary.json" "agent $id's mission did not complete"
  expect_in_file "\"interrupted\": false" "$tmp/a$id/summary.json" "agent $id's summary is not a clean end"
  want=$(event_order "$tmp/emu/events.csv" "$id")
  got=$(event_order "$tmp/a$id/events.csv" "$id")
  [ -n "$want" ] || fail "the emulated run has no events for MAV $id"
  [ "$got" = "$want" ] || fail "MAV $id's event order differs from the emulated run:
  emulated: $(echo $want)
  agent:    $(echo $got)"
  check_csv_whole "$tmp/a$id"
done

# MAV 1's messages crossed the veth: MAV 2 learned MAV 1 at 10.77.0.1 and logged the packets as received
expect_in_file "peer_discovered,MAV 1 at 10.77.0.1:14600" "$tmp/a2/events.csv" "MAV 2 never discovered MAV 1 over the veth"
received=$(awk -F, 'NR > 1 && $2 == 1 && $3 == 2 && $7 == 1' "$tmp/a2/packets.csv" | wc -l)
[ "$received" -ge 1 ] || fail "MAV 2's packets.csv has no packet from MAV 1"
emulated=$(awk -F, 'NR > 1 && $2 == 1 && $3 == 2 && $7 == 1' "$tmp/emu/packets.csv" | wc -l)
echo "MAV 2 received $received packets from MAV 1 over the veth (emulated run: $emulated)"

[ "$failures" -eq 0 ] || exit 1
echo "PASS: two agents over a veth pair flew the two-MAV mission in the emulated run's event order"
