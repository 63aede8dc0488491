#!/usr/bin/env bash
# Realtime run of the 2-D case through launch.sh: must meet the task (EXIT_TASK_MET), apart from
# the known realtime funnel gap the certificate monitor reports (lib.sh realtime_outcome_ok).
#   realtime_run.sh DOMAIN [SCENARIO]
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
domain=${1:?domain id}
scenario=${2:-$STT_SOURCE_DIR/tests/services/data/realtime_2d.yaml}
spawn "$WORK/launch.log" env STT_BIN_DIR="$STT_BIN_DIR" "$STT_SOURCE_DIR/deploy/launch.sh" \
  "$scenario" --realtime --out "$WORK/rt" --domain "$domain"
rc=0; wait_pid "$SPAWNED_PID" 900 || rc=$?
cat "$WORK/launch.log"
cat "$WORK/rt/summary.json" 2>/dev/null
(( rc == 124 )) && fail "realtime run timed out"
realtime_outcome_ok "$rc" "$WORK/rt/summary.json" ||
  { tail -n 5 "$WORK"/rt/*.log >&2; fail "realtime run exited $rc ($(exit_name "$rc"))"; }
echo "PASS realtime run"
