#!/usr/bin/env bash
# Load (docs/FAULTS.md): a realtime run while CPU hogs (one busy loop per core, same priority as
# the stack) saturate every core. The stack may degrade, but only by braking: the stale commands
# (the plant's bounded brake) and flagged commands (the controller's) are counted and printed,
# and the run has zero tube exits, zero collisions and |tau| <= tau_max at every step, and
# reaches the target (under loss or load the funnel is not guaranteed: lib.sh degraded_realtime_outcome_ok).
#   cpu_load.sh DOMAIN [SCENARIO]
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
domain=${1:?domain id}
scenario=${2:-$STT_SOURCE_DIR/tests/services/data/realtime_short.yaml}
cores=$(nproc)
for _ in $(seq 1 "$cores"); do spawn /dev/null bash -c 'while :; do :; done'; done
hogs=("${SPAWNED_PIDS[@]}")
echo "load: ${#hogs[@]} busy loops on $cores cores (pids ${hogs[*]})"
spawn "$WORK/launch.log" env STT_BIN_DIR="$STT_BIN_DIR" "$STT_SOURCE_DIR/deploy/launch.sh" \
  "$scenario" --realtime --out "$WORK/rt" --domain "$domain" --timeout 20
rc=0; wait_pid "$SPAWNED_PID" 900 || rc=$?
for pid in "${hogs[@]}"; do kill -0 "$pid" 2>/dev/null || fail "a CPU hog died during the run"; done
cat "$WORK/launch.log"
(( rc == 124 )) && fail "realtime run under load timed out"
python3 - "$WORK/rt" <<'PY' || fail "the run under load violated a bound"
import json, sys
s = json.load(open(sys.argv[1] + "/summary.json")); r = json.load(open(sys.argv[1] + "/stack_report.json"))
print(f"under load: {s['steps']} steps, stale commands (plant brake) {r['stale_commands']}, "
      f"flagged commands {s['flagged_commands']}, faults {len(r['fault_log'])}, latency p99 "
      f"{r.get('latency_us', {}).get('p99')} us, max |tau|/tau_max {s['max_tau_ratio']:.4f}, "
      f"tube exits {s['tube_exits']}, collisions {s['collisions']}")
assert s["tube_exits"] == 0 and s["collisions"] == 0 and s["max_tau_ratio"] <= 1.0
PY
degraded_realtime_outcome_ok "$rc" "$WORK/rt/summary.json" ||
  { tail -n 5 "$WORK"/rt/*.log >&2; fail "realtime run under load exited $rc ($(exit_name "$rc"))"; }
no_command_beyond_bound "$WORK/rt"
echo "PASS realtime under CPU load (launch.sh exit $rc)"
