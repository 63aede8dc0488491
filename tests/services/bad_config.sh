#!/usr/bin/env bash
# A bad scenario or profile stops every process with a clear error (exit 2) before any DDS
# entity exists, and launch.sh reports it and leaves no process behind.
#   bad_config.sh DOMAIN
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
domain=${1:?domain id}
good=$STT_SOURCE_DIR/tests/services/data/lockstep_short.yaml
bad=$STT_SOURCE_DIR/tests/data/scenarios/non_finite.yaml  # tube.k1: .nan

for b in stt-plant-sim stt-obstacle-tracker stt-tube-generator stt-controller; do
  # Bad scenario: exit 2, the key named.
  spawn "$WORK/$b.scenario.log" "$STT_BIN_DIR/$b" --scenario "$bad" --domain "$domain"
  rc=0; wait_pid "$SPAWNED_PID" 30 || rc=$?
  (( rc == 2 )) || { cat "$WORK/$b.scenario.log" >&2; fail "$b with a bad scenario exited $rc, expected 2"; }
  grep -q "tube.k1" "$WORK/$b.scenario.log" || fail "$b did not name the key tube.k1"
  # Missing scenario file.
  spawn "$WORK/$b.noscenario.log" "$STT_BIN_DIR/$b" --scenario /nonexistent.yaml --domain "$domain"
  rc=0; wait_pid "$SPAWNED_PID" 30 || rc=$?
  (( rc == 2 )) || fail "$b with a missing scenario exited $rc, expected 2"
  # Missing profile file.
  spawn "$WORK/$b.profile.log" "$STT_BIN_DIR/$b" --scenario "$good" --profile /nonexistent.xml \
    --domain "$domain"
  rc=0; wait_pid "$SPAWNED_PID" 30 || rc=$?
  (( rc == 2 )) || { cat "$WORK/$b.profile.log" >&2; fail "$b with a missing profile exited $rc"; }
  grep -q "/nonexistent.xml" "$WORK/$b.profile.log" || fail "$b did not name the profile path"
  # A profile without our participant/endpoint profiles.
  spawn "$WORK/$b.profile2.log" env -u FASTRTPS_DEFAULT_PROFILES_FILE "$STT_BIN_DIR/$b" \
    --scenario "$good" --profile /work/shared/design/loopback-profile.xml --domain "$domain"
  rc=0; wait_pid "$SPAWNED_PID" 30 || rc=$?
  (( rc == 2 )) || { cat "$WORK/$b.profile2.log" >&2; fail "$b with a foreign profile exited $rc"; }
  grep -q "stt_participant" "$WORK/$b.profile2.log" || fail "$b did not name the missing profile"
done
echo "each service: bad scenario / missing scenario / bad profile -> exit 2 with the cause"

# The whole stack through launch.sh.
spawn "$WORK/launch_bad.log" env STT_BIN_DIR="$STT_BIN_DIR" "$STT_SOURCE_DIR/deploy/launch.sh" \
  "$bad" --out "$WORK/bad" --domain "$domain"
launch=$SPAWNED_PID
rc=0; wait_pid "$launch" 60 || rc=$?
(( rc == 2 )) || { cat "$WORK/launch_bad.log" >&2; fail "launch.sh with a bad scenario exited $rc"; }
grep -q "tube.k1" "$WORK/launch_bad.log" || fail "launch.sh did not show the error"
pgrep -P "$launch" >/dev/null && fail "launch.sh left children running"
spawn "$WORK/launch_prof.log" env STT_BIN_DIR="$STT_BIN_DIR" "$STT_SOURCE_DIR/deploy/launch.sh" \
  "$good" --out "$WORK/prof" --profile /nonexistent.xml --domain "$domain"
rc=0; wait_pid "$SPAWNED_PID" 60 || rc=$?
(( rc == 2 )) || fail "launch.sh with a missing profile exited $rc"
grep -q "nonexistent.xml" "$WORK/launch_prof.log" || fail "launch.sh did not name the profile"
echo "PASS bad configuration"
