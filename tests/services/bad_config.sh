#!/usr/bin/env bash
# A bad scenario or profile stops every process with a clear error (EXIT_CONFIG) before any DDS
# entity exists; an infeasible design is refused (EXIT_INFEASIBLE); launch.sh reports either,
# exits with the plant simulator's code and leaves no process of its run behind.
#   bad_config.sh DOMAIN
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
domain=${1:?domain id}
good=$STT_SOURCE_DIR/tests/services/data/lockstep_short.yaml
bad=$STT_SOURCE_DIR/tests/data/scenarios/non_finite.yaml  # tube.k1: .nan
foreign=$STT_SOURCE_DIR/tests/services/data/participant_only_profile.xml
infeasible=$STT_SOURCE_DIR/deploy/scenarios/spacecraft_paper_gains.yaml  # tau_bar[0] too small

expect_code() {  # expect_code RC EXPECTED WHAT LOG
  (( $1 == $2 )) || { cat "$4" >&2; fail "$3 exited $1 ($(exit_name "$1")), expected $2 ($(exit_name "$2"))"; }
}

for b in stt-plant-sim stt-world stt-obstacle-tracker stt-tube-generator stt-controller; do
  # Bad scenario: the key named.
  spawn "$WORK/$b.scenario.log" "$STT_BIN_DIR/$b" --scenario "$bad" --domain "$domain"
  rc=0; wait_pid "$SPAWNED_PID" 30 || rc=$?
  expect_code "$rc" "$EXIT_CONFIG" "$b with a bad scenario" "$WORK/$b.scenario.log"
  grep -q "tube.k1" "$WORK/$b.scenario.log" || fail "$b did not name the key tube.k1"
  # Missing scenario file.
  spawn "$WORK/$b.noscenario.log" "$STT_BIN_DIR/$b" --scenario /nonexistent.yaml --domain "$domain"
  rc=0; wait_pid "$SPAWNED_PID" 30 || rc=$?
  expect_code "$rc" "$EXIT_CONFIG" "$b with a missing scenario" "$WORK/$b.noscenario.log"
  # Missing profile file.
  spawn "$WORK/$b.profile.log" "$STT_BIN_DIR/$b" --scenario "$good" --profile /nonexistent.xml \
    --domain "$domain"
  rc=0; wait_pid "$SPAWNED_PID" 30 || rc=$?
  expect_code "$rc" "$EXIT_CONFIG" "$b with a missing profile" "$WORK/$b.profile.log"
  grep -q "/nonexistent.xml" "$WORK/$b.profile.log" || fail "$b did not name the profile path"
  # A profile without our participant/endpoint profiles.
  spawn "$WORK/$b.profile2.log" env -u FASTRTPS_DEFAULT_PROFILES_FILE "$STT_BIN_DIR/$b" \
    --scenario "$good" --profile "$foreign" --domain "$domain"
  rc=0; wait_pid "$SPAWNED_PID" 30 || rc=$?
  expect_code "$rc" "$EXIT_CONFIG" "$b with a foreign profile" "$WORK/$b.profile2.log"
  grep -q "stt_participant" "$WORK/$b.profile2.log" || fail "$b did not name the missing profile"
done
echo "each service: bad scenario / missing scenario / bad profile -> exit $EXIT_CONFIG with the cause"

# no_leftovers OUT LOG: after launch.sh has exited, no process it started may be alive: neither a
# PID it reported ("pids ..." in LOG) nor any process given `--out OUT` (this test's own folder).
# Leftovers are killed (they are this test's) and fail the test.
no_leftovers() {
  local out=$1 log=$2 pid left=()
  for pid in $(sed -n 's/.*(pids \([0-9 ]*\)).*/\1/p' "$log"); do
    kill -0 "$pid" 2>/dev/null && left+=("$pid")
  done
  for pid in $(pgrep -f -- "--out $out( |$)"); do left+=("$pid"); done
  (( ${#left[@]} == 0 )) && return 0
  mapfile -t left < <(printf '%s\n' "${left[@]}" | sort -un)
  ps -o pid=,args= -p "${left[*]// /,}" >&2
  kill -KILL "${left[@]}" 2>/dev/null
  fail "launch.sh left processes running: ${left[*]}"
}

# The whole stack through launch.sh: a bad scenario (every process refuses it) ...
spawn "$WORK/launch_bad.log" env STT_BIN_DIR="$STT_BIN_DIR" "$STT_SOURCE_DIR/deploy/launch.sh" \
  "$bad" --out "$WORK/bad" --domain "$domain"
rc=0; wait_pid "$SPAWNED_PID" 60 || rc=$?
expect_code "$rc" "$EXIT_CONFIG" "launch.sh with a bad scenario" "$WORK/launch_bad.log"
grep -q "tube.k1" "$WORK/launch_bad.log" || fail "launch.sh did not show the error"
grep -q "(pids [0-9]" "$WORK/launch_bad.log" || fail "launch.sh did not report the PIDs it started"
no_leftovers "$WORK/bad" "$WORK/launch_bad.log"
# ... an infeasible design: only the plant simulator refuses it, the three other processes start
# normally and wait for their peers, so launch.sh has to stop them ...
spawn "$WORK/launch_infeasible.log" env STT_BIN_DIR="$STT_BIN_DIR" \
  "$STT_SOURCE_DIR/deploy/launch.sh" "$infeasible" --out "$WORK/infeasible" --domain "$domain"
rc=0; wait_pid "$SPAWNED_PID" 60 || rc=$?
expect_code "$rc" "$EXIT_INFEASIBLE" "launch.sh with an infeasible design" "$WORK/launch_infeasible.log"
grep -q "tau_bar\[0\]" "$WORK/launch_infeasible.log" || fail "launch.sh did not show the failing condition"
no_leftovers "$WORK/infeasible" "$WORK/launch_infeasible.log"
# ... and a missing profile (refused before anything starts).
spawn "$WORK/launch_prof.log" env STT_BIN_DIR="$STT_BIN_DIR" "$STT_SOURCE_DIR/deploy/launch.sh" \
  "$good" --out "$WORK/prof" --profile /nonexistent.xml --domain "$domain"
rc=0; wait_pid "$SPAWNED_PID" 60 || rc=$?
expect_code "$rc" "$EXIT_CONFIG" "launch.sh with a missing profile" "$WORK/launch_prof.log"
grep -q "nonexistent.xml" "$WORK/launch_prof.log" || fail "launch.sh did not name the profile"
echo "PASS bad configuration"
