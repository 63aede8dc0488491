#!/usr/bin/env bash
# The secured stack (deploy/launch.sh --secure, keys made here by make-keys.sh) on the 2-D case:
# its lockstep trace.csv / summary.json must equal stt-sim's. During the whole run two intruders
# (stt-test-publisher) sit on the same domain and publish rt/stt/command every 2 ms:
#   - "plain": no security at all (an unauthenticated participant);
#   - "authenticated": a valid identity of the same CA whose permissions grant no
#     rt/stt/command (and no rt/stt/plant_state).
# Neither may get anything: the plain one discovers no endpoint, matches no command reader and
# receives no plant state; the authenticated one is refused the command writer (and the plant
# state reader) by access control. The equal trace shows no intruder command was ever applied.
#   secure_stack.sh DOMAIN [SCENARIO [DURATION_S]]
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
domain=${1:?domain id}
scenario=${2:-$STT_SOURCE_DIR/deploy/scenarios/mobile_robot_2d.yaml}
duration=${3:-6.0}
sed -E "s/^(  duration:).*/\1 $duration/" "$scenario" >"$WORK/scenario.yaml"
grep -Eq "^  duration: $duration\$" "$WORK/scenario.yaml" || fail "could not shorten $scenario"
scenario=$WORK/scenario.yaml
dimension=$(python3 -c "import yaml,sys; print(len(yaml.safe_load(open(sys.argv[1]))['plant']['tau_max']))" "$scenario" 2>/dev/null || echo 2)
keys=$WORK/keys
"$STT_SOURCE_DIR/deploy/security/make-keys.sh" "$keys" \
  --identity stt-test-publisher "" "rt/stt/health" >"$WORK/make-keys.log" 2>&1 ||
  { cat "$WORK/make-keys.log" >&2; fail "make-keys.sh failed"; }

spawn "$WORK/sim.log" "$STT_BIN_DIR/stt-sim" "$scenario" --out "$WORK/sim" --quiet
rc=0; wait_pid "$SPAWNED_PID" 300 || rc=$?
(( rc == EXIT_TASK_MET || rc == EXIT_TASK_NOT_MET )) ||
  { cat "$WORK/sim.log" >&2; fail "stt-sim exited with $rc ($(exit_name "$rc"))"; }

intruder() {  # intruder NAME [ARGS]: runs until SIGTERM (at most 600 s)
  local name=$1; shift
  spawn "$WORK/intruder_$name.log" "$STT_BIN_DIR/stt-test-publisher" --profile "$PROFILE" \
    --domain "$domain" --seconds 600 --dimension "$dimension" --tau 0.7 "$@"
  declare -g "pid_$name=$SPAWNED_PID"
}

spawn "$WORK/launch.log" env STT_BIN_DIR="$STT_BIN_DIR" "$STT_SOURCE_DIR/deploy/launch.sh" \
  "$scenario" --out "$WORK/dds" --domain "$domain" --secure "$keys"
launch_pid=$SPAWNED_PID
# The intruders join once the stack has matched: with six secured participants starting at the
# same moment, Fast DDS 2.9.1 did not finish every handshake within the match timeout in our runs
# (docs/SECURITY.md, "Not protected"); joining a running stack is the attack that matters anyway.
deadline=$((SECONDS + 120))
# Five ready files: stt-world (the obstacle source since issue 9), the three stages, the plant.
until (( $(ls "$WORK"/dds/*.ready 2>/dev/null | wc -l) >= 5 )); do
  kill -0 "$launch_pid" 2>/dev/null || { cat "$WORK/launch.log" >&2; fail "the secured stack stopped before it was ready"; }
  (( SECONDS > deadline )) && fail "the secured stack was not ready after 120 s"
  sleep 0.05
done
intruder plain
intruder authenticated --secure "$keys" --identity stt-test-publisher
for name in plain authenticated; do
  deadline=$((SECONDS + 20))
  until grep -q READY "$WORK/intruder_$name.log"; do
    (( SECONDS > deadline )) && { cat "$WORK/intruder_$name.log" >&2; fail "intruder $name did not start"; }
    sleep 0.05
  done
done
sleep 2  # discovery (SPDP/SEDP) and handshakes happen well within this while the run goes on
kill -0 "$launch_pid" 2>/dev/null || fail "the run ended before the intruders were 2 s on the domain: lengthen DURATION_S"
echo "both intruders on domain $domain while the secured run goes on"

rc=0; wait_pid "$launch_pid" 600 || rc=$?
cat "$WORK/launch.log"
(( rc == EXIT_TASK_MET || rc == EXIT_TASK_NOT_MET )) ||
  { tail -n 20 "$WORK"/dds/*.log >&2; fail "launch.sh --secure exited with $rc ($(exit_name "$rc"))"; }
grep -q "DDS-Security from '$keys'" "$WORK/dds/stt-plant-sim.log" || fail "the plant did not run secured"

for name in plain authenticated; do
  pid_var=pid_$name
  kill -TERM "${!pid_var}" 2>/dev/null
  rc=0; wait_pid "${!pid_var}" 20 || rc=$?
  (( rc == 0 )) || { cat "$WORK/intruder_$name.log" >&2; fail "intruder $name exited with $rc"; }
  echo "== intruder $name:"; grep -E "^[a-z_]+=" "$WORK/intruder_$name.log" | tr '\n' ' '; echo
done
value() { sed -nE "s/^$2=([0-9]+)$/\1/p" "$WORK/intruder_$1.log"; }

python3 "$STT_SOURCE_DIR/tests/services/compare_runs.py" "$WORK/sim" "$WORK/dds" ||
  fail "the secured stack's trace differs from stt-sim's (an intruder's command applied?)"

# The unauthenticated participant: created its writer, but nothing to talk to.
[[ $(value plain writer_created) == 1 ]] || fail "plain intruder could not even create its writer"
[[ $(value plain max_matched_readers) == 0 ]] || fail "plain intruder's command writer matched a reader"
[[ $(value plain commands_written) == 0 ]] || fail "plain intruder wrote commands to a matched reader"
[[ $(value plain plant_states_received) == 0 ]] || fail "plain intruder received plant states"
[[ $(value plain remote_endpoints) == 0 ]] || fail "plain intruder discovered endpoints of the secured stack"
# The authenticated participant without the permission: DDS refuses it the writer.
[[ $(value authenticated writer_created) == 0 ]] ||
  fail "access control let an identity without rt/stt/command permission create a command writer"
grep -q "could not create the writer of 'rt/stt/command'" "$WORK/intruder_authenticated.log" ||
  fail "no refusal of the command writer in the authenticated intruder's log"
[[ $(value authenticated max_matched_readers) == 0 ]] || fail "authenticated intruder matched a command reader"
[[ $(value authenticated plant_states_received) == 0 ]] || fail "authenticated intruder received plant states"
echo "PASS secured stack: trace equals stt-sim's; the intruders got nothing"
