#!/usr/bin/env bash
# Lockstep full stack (deploy/launch.sh) vs the in-process runner (stt-sim) on the same
# scenario: trace.csv must agree to 1e-9 at every step, summary.json in every number but the
# wall time.   lockstep_equality.sh DOMAIN [SCENARIO [DURATION_S]]
# DURATION_S shortens the scenario's sim.duration (a copy in the work folder), so the full
# case studies can be compared over their first seconds within the CI budget.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
domain=${1:?domain id}
scenario=${2:-$STT_SOURCE_DIR/tests/services/data/lockstep_short.yaml}
if [[ -n ${3:-} ]]; then
  sed -E "s/^(  duration:).*/\1 $3/" "$scenario" > "$WORK/shortened.yaml"
  scenario=$WORK/shortened.yaml
fi

spawn "$WORK/sim.log" "$STT_BIN_DIR/stt-sim" "$scenario" --out "$WORK/sim" --quiet
rc=0; wait_pid "$SPAWNED_PID" 300 || rc=$?
(( rc == 124 )) && fail "stt-sim timed out"
(( rc == EXIT_TASK_MET || rc == EXIT_TASK_NOT_MET )) ||
  { cat "$WORK/sim.log" >&2; fail "stt-sim exited with $rc ($(exit_name "$rc"))"; }

spawn "$WORK/launch.log" env STT_BIN_DIR="$STT_BIN_DIR" "$STT_SOURCE_DIR/deploy/launch.sh" \
  "$scenario" --out "$WORK/dds" --domain "$domain"
rc=0; wait_pid "$SPAWNED_PID" 600 || rc=$?
cat "$WORK/launch.log"
(( rc == 124 )) && fail "launch.sh timed out"
(( rc == EXIT_TASK_MET || rc == EXIT_TASK_NOT_MET )) ||
  { tail -n 20 "$WORK"/dds/*.log >&2; fail "launch.sh exited with $rc ($(exit_name "$rc"))"; }

python3 "$(dirname "${BASH_SOURCE[0]}")/compare_runs.py" "$WORK/sim" "$WORK/dds" || fail "traces differ"
[[ -f $WORK/dds/obstacles.csv ]] || fail "no obstacles.csv from the stack"
cmp -s "$WORK/sim/obstacles.csv" "$WORK/dds/obstacles.csv" || fail "obstacles.csv differ"
echo "PASS lockstep equality"
