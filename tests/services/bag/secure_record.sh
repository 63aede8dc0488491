#!/usr/bin/env bash
# stt-record and stt-topic on a secured stack (deploy/launch.sh --secure DIR --record BAG; keys
# made here by make-keys.sh, with identities for stt-record and stt-topic that may subscribe to
# every stack topic):
#   - the secured recorder stores every step of every per-step topic, and sees no loss;
#   - a secured stt-topic echoes a plant state during the run;
#   - a plain recorder (no keys) on the same domain in every partition records nothing, and a
#     secured stt-topic's peer without keys echoes nothing.
#   secure_record.sh DOMAIN [SCENARIO [DURATION_S]]
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
domain=${1:?domain id}
scenario=${2:-$STT_SOURCE_DIR/deploy/scenarios/mobile_robot_2d.yaml}
duration=${3:-8.0}
sed -E "s/^(  duration:).*/\1 $duration/" "$scenario" >"$WORK/scenario.yaml"
scenario=$WORK/scenario.yaml
topics=rt/stt/plant_state,rt/stt/obstacle_measurements,rt/stt/obstacle_estimates,rt/stt/tube,rt/stt/command,rt/stt/sim_events,rt/stt/health
keys=$WORK/keys
"$STT_SOURCE_DIR/deploy/security/make-keys.sh" "$keys" --identity stt-record "" "$topics" \
  --identity stt-topic "" "$topics" >"$WORK/make-keys.log" 2>&1 ||
  { cat "$WORK/make-keys.log" >&2; fail "make-keys.sh failed"; }

# The plain recorder listens first, in every partition (its default), until stopped.
spawn "$WORK/plain_record.log" "$STT_BIN_DIR/stt-record" --out "$WORK/plain_bag" \
  --domain "$domain" --profile "$PROFILE" --quiet
plain_pid=$SPAWNED_PID
spawn "$WORK/launch.log" env STT_BIN_DIR="$STT_BIN_DIR" "$STT_SOURCE_DIR/deploy/launch.sh" \
  "$scenario" --out "$WORK/run" --domain "$domain" --secure "$keys" --record "$WORK/bag"
launch_pid=$SPAWNED_PID
deadline=$((SECONDS + 120))
# Five ready files besides the recorder's: stt-world (the obstacle source since issue 9), the
# three stages, the plant (with "== 4" the wait passed only when it caught the fifth not yet there).
until (( $(ls "$WORK"/run/*.ready 2>/dev/null | grep -vc stt-record) >= 5 )); do
  kill -0 "$launch_pid" 2>/dev/null || { cat "$WORK/launch.log" >&2; fail "the secured stack stopped before it was ready"; }
  (( SECONDS > deadline )) && fail "the secured stack was not ready after 120 s"
  sleep 0.05
done
# During the run: a secured stt-topic gets a plant state, a plain one none.
timeout 60 "$STT_BIN_DIR/stt-topic" --domain "$domain" --profile "$PROFILE" --secure "$keys" \
  --partition "*" --timeout 30 echo /stt/plant_state --once >"$WORK/echo_secure.txt" 2>&1 ||
  { cat "$WORK/echo_secure.txt" >&2; fail "secured stt-topic echo failed"; }
grep -q "^seq: " "$WORK/echo_secure.txt" || { cat "$WORK/echo_secure.txt" >&2; fail "secured stt-topic echoed no plant state"; }
rc=0
timeout 60 "$STT_BIN_DIR/stt-topic" --domain "$domain" --profile "$PROFILE" --timeout 2 \
  echo /stt/plant_state --once >"$WORK/echo_plain.txt" 2>&1 || rc=$?
(( rc == 1 )) || { cat "$WORK/echo_plain.txt" >&2; fail "plain stt-topic echo exited with $rc, want 1 (unknown topic)"; }
kill -0 "$launch_pid" 2>/dev/null || fail "the run ended before both stt-topic checks: lengthen DURATION_S"

rc=0; wait_pid "$launch_pid" 600 || rc=$?
cat "$WORK/launch.log"
(( rc == EXIT_TASK_MET || rc == EXIT_TASK_NOT_MET )) ||
  { tail -n 20 "$WORK"/run/*.log >&2; fail "launch.sh --secure --record exited with $rc ($(exit_name "$rc"))"; }
kill -INT "$plain_pid"
rc=0; wait_pid "$plain_pid" 30 || rc=$?
(( rc == 0 )) || { cat "$WORK/plain_record.log" >&2; fail "plain recorder exited with $rc"; }
cat "$WORK/plain_record.log"
grep -q "DDS-Security from '$keys'" "$WORK/run/stt-plant-sim.log" || fail "the plant did not run secured"

steps=$(( $(wc -l < "$WORK/run/trace.csv") - 1 ))
"$STT_BIN_DIR/stt-bag" info "$WORK/bag" > "$WORK/info.txt" || fail "stt-bag info of the secured bag failed"
"$STT_BIN_DIR/stt-bag" info "$WORK/plain_bag" > "$WORK/plain_info.txt" || fail "stt-bag info of the plain bag failed"
cat "$WORK/info.txt" "$WORK/plain_info.txt"
for t in /stt/plant_state /stt/obstacle_measurements /stt/obstacle_estimates /stt/tube /stt/command; do
  grep -Eq "Topic: $t \| Type: \S+ \| Count: $steps \| Serialization Format: cdr \| Lost: 0$" "$WORK/info.txt" ||
    fail "secured bag: $t has not $steps messages with none lost"
done
grep -q "^Messages:          0$" "$WORK/plain_info.txt" || fail "the recorder without keys recorded messages of the secured stack"
grep -q "0 messages on 0 topics" "$WORK/plain_record.log" || fail "the recorder without keys saw topics of the secured stack"
echo "PASS secured recording: $steps steps on every per-step topic; nothing without keys"
