#!/usr/bin/env bash
# A loopback capture (tcpdump on lo, inside the test's network namespace) of the same lockstep run
# twice, plain and secured (--secure, keys made here), on a UDP-only copy of the loopback profile
# (shared memory would bypass the capture). tshark's RTPS dissector then decides:
#   plain run (the control: proves the check can fail): the topic names rt/stt/plant_state and
#     rt/stt/command travel in clear (SEDP), and at least one user DATA submessage per step
#     carries a plant state / command payload in clear (source_id "stt-plant-sim" /
#     "stt-controller");
#   secured run: no packet holds either topic name (but the authentication handshake, which
#     carries the signed permissions documents in clear), no DATA/DATA_FRAG submessage of a user writer
#     exists at all, and the messages are wrapped in SRTPS_PREFIX (0x33) secure submessages, at
#     least one per step.
#   capture.sh DOMAIN [SCENARIO]
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
domain=${1:?domain id}
scenario=${2:-$STT_SOURCE_DIR/tests/services/data/lockstep_short.yaml}
command -v tcpdump >/dev/null || fail "tcpdump is not installed (deploy/install-deps.sh)"
command -v tshark >/dev/null || fail "tshark is not installed (deploy/install-deps.sh)"
keys=$WORK/keys
"$STT_SOURCE_DIR/deploy/security/make-keys.sh" "$keys" >"$WORK/make-keys.log" 2>&1 ||
  { cat "$WORK/make-keys.log" >&2; fail "make-keys.sh failed"; }

# UDP-only: the loopback profile without the shared-memory transport in <userTransports>.
udp_profile=$WORK/loopback_udp.xml
python3 - "$PROFILE" "$udp_profile" <<'PY' || fail "could not make the UDP-only profile"
import re, sys
text = open(sys.argv[1]).read()
new, n = re.subn(r"(<userTransports>.*?)\s*<transport_id>shm</transport_id>(.*?</userTransports>)",
                 r"\1\2", text, flags=re.S)
assert n == 1, "no shm transport in <userTransports>"
open(sys.argv[2], "w").write(new)
PY
grep -A3 "<userTransports>" "$udp_profile" | grep -q shm && fail "shm still in the UDP-only profile"

capture() {  # capture MODE [LAUNCH ARGS]: writes $WORK/MODE.pcap and $WORK/MODE/ (run outputs)
  local mode=$1; shift
  spawn "$WORK/tcpdump_$mode.log" tcpdump -i lo -U -n -w "$WORK/$mode.pcap" udp
  local tcpdump_pid=$SPAWNED_PID deadline=$((SECONDS + 20))
  until grep -q "listening on lo" "$WORK/tcpdump_$mode.log"; do
    kill -0 "$tcpdump_pid" 2>/dev/null || { cat "$WORK/tcpdump_$mode.log" >&2; fail "tcpdump exited"; }
    (( SECONDS > deadline )) && fail "tcpdump did not start"
    sleep 0.05
  done
  spawn "$WORK/launch_$mode.log" env STT_BIN_DIR="$STT_BIN_DIR" FASTRTPS_DEFAULT_PROFILES_FILE="$udp_profile" \
    "$STT_SOURCE_DIR/deploy/launch.sh" "$scenario" --profile "$udp_profile" --out "$WORK/$mode" \
    --domain "$domain" "$@"
  local rc=0
  wait_pid "$SPAWNED_PID" 300 || rc=$?
  # tcpdump may still be draining its socket buffer when the run ends: stop it only once the
  # capture file has stopped growing for a second (a run's last steps would be cut otherwise).
  local size=-1 stable_since=$SECONDS drain_deadline=$((SECONDS + 15))
  while (( SECONDS - stable_since < 1 && SECONDS < drain_deadline )); do
    local now_size; now_size=$(stat -c %s "$WORK/$mode.pcap" 2>/dev/null || echo 0)
    (( now_size != size )) && { size=$now_size; stable_since=$SECONDS; }
    sleep 0.2
  done
  kill -INT "$tcpdump_pid" 2>/dev/null
  wait_pid "$tcpdump_pid" 20 >/dev/null
  (( rc == EXIT_TASK_MET || rc == EXIT_TASK_NOT_MET )) ||
    { cat "$WORK/launch_$mode.log" >&2; fail "$mode run: launch.sh exited with $rc ($(exit_name "$rc"))"; }
  echo "$mode run: exit $rc, $(($(wc -l <"$WORK/$mode/trace.csv") - 1)) steps, $(grep -Eo '[0-9]+ packets captured' "$WORK/tcpdump_$mode.log")"
}
count() {  # count PCAP FILTER: packets that match the tshark display filter
  tshark -n -r "$1" -Y "$2" 2>/dev/null | wc -l
}
user_data='(rtps.sm.id == 0x15 || rtps.sm.id == 0x16) && (rtps.sm.wrEntityId.entityKind == 0x02 || rtps.sm.wrEntityId.entityKind == 0x03)'

capture plain
capture secure --secure "$keys"
grep -q "DDS-Security from '$keys'" "$WORK/secure/stt-plant-sim.log" || fail "the secured run was not secured"
steps=$(($(wc -l <"$WORK/plain/trace.csv") - 1))
(( steps > 10 )) || fail "only $steps steps: too short to judge"

failures=0
check() {  # check WHAT VALUE OP LIMIT
  if [ "$2" "$3" "$4" ]; then echo "ok   $1: $2 ($3 $4)"; else echo "FAIL $1: $2 (want $3 $4)" >&2; failures=$((failures + 1)); fi
}
p=$WORK/plain.pcap s=$WORK/secure.pcap
check "plain: RTPS packets the dissector recognised" "$(count "$p" rtps)" -ge "$steps"
check "plain: packets naming rt/stt/plant_state" "$(count "$p" 'frame contains "rt/stt/plant_state"')" -ge 1
check "plain: packets naming rt/stt/command" "$(count "$p" 'frame contains "rt/stt/command"')" -ge 1
check "plain: clear plant samples (user DATA from stt-plant-sim)" \
  "$(count "$p" "$user_data && rtps.issueData contains \"stt-plant-sim\"")" -ge "$steps"
# Commands: one per step, so one packet per step with no margin; a sample can also share a packet
# with another, so nine in ten steps is what the control requires (the point is that they are clear).
check "plain: clear command samples (user DATA from stt-controller)" \
  "$(count "$p" "$user_data && rtps.issueData contains \"stt-controller\"")" -ge "$((steps * 9 / 10))"
check "secure: RTPS packets the dissector recognised" "$(count "$s" rtps)" -ge "$steps"
# The handshake (ParticipantStatelessMessage, writer 0x000201c3) carries each participant's
# signed permissions document in clear, and that names the topics it grants (docs/SECURITY.md);
# anywhere else a topic name would be clear discovery data.
handshake='rtps.sm.wrEntityId == 0x000201c3'
check "secure: packets naming rt/stt/plant_state outside the handshake" \
  "$(count "$s" "frame contains \"rt/stt/plant_state\" && !($handshake)")" -eq 0
check "secure: packets naming rt/stt/command outside the handshake" \
  "$(count "$s" "frame contains \"rt/stt/command\" && !($handshake)")" -eq 0
check "secure: user DATA/DATA_FRAG submessages in clear" "$(count "$s" "$user_data")" -eq 0
check "secure: packets with SRTPS_PREFIX (secure RTPS message)" "$(count "$s" 'rtps.sm.id == 0x33')" -ge "$steps"
echo "secure run, submessage kinds seen (id: packets):"
tshark -n -r "$s" -Y rtps -T fields -e rtps.sm.id 2>/dev/null | tr ',' '\n' | sort | uniq -c | sort -rn | head -12
(( failures == 0 )) || fail "$failures check(s) failed"
echo "PASS capture: no clear sample of rt/stt/plant_state or rt/stt/command in the secured run"
