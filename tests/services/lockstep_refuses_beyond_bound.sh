#!/usr/bin/env bash
# The lockstep plant refuses a command beyond its input bound as the realtime plant does
# (docs/BRIDGE.md, item 2): dropped and counted, the bounded brake applied for that step, the run
# goes on. The stack runs the short lockstep scenario; stt-plant-sim alone (launch.sh --plant CMD)
# gets a copy whose bounds.tau_max is 1000 times smaller, so the controller's commands exceed the
# plant's bound.   lockstep_refuses_beyond_bound.sh DOMAIN
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
domain=${1:?domain id}
scenario=$STT_SOURCE_DIR/tests/services/data/lockstep_short.yaml
sed -E 's/^(  tau_max:) \[13\.0, 13\.0\]$/\1 [0.013, 0.013]/' "$scenario" > "$WORK/plant.yaml"
grep -q '^  tau_max: \[0.013, 0.013\]$' "$WORK/plant.yaml" || fail "could not shrink the plant's tau_max"
# The plant's command line: launch.sh appends --scenario SCENARIO; the plant reads its own copy.
cat > "$WORK/plant.sh" <<SH
#!/usr/bin/env bash
args=()
while (( \$# )); do
  if [[ \$1 == --scenario ]]; then args+=(--scenario "$WORK/plant.yaml"); shift 2
  else args+=("\$1"); shift; fi
done
exec "$STT_BIN_DIR/stt-plant-sim" --allow-infeasible "\${args[@]}"
SH
chmod +x "$WORK/plant.sh"

spawn "$WORK/launch.log" env STT_BIN_DIR="$STT_BIN_DIR" "$STT_SOURCE_DIR/deploy/launch.sh" \
  "$scenario" --plant "$WORK/plant.sh" --out "$WORK/run" --domain "$domain"
rc=0; wait_pid "$SPAWNED_PID" 300 || rc=$?
cat "$WORK/launch.log"
(( rc == 124 )) && fail "launch.sh timed out"
(( rc == EXIT_TASK_MET || rc == EXIT_TASK_NOT_MET )) ||
  { tail -n 20 "$WORK"/run/*.log >&2; fail "launch.sh exited with $rc ($(exit_name "$rc"))"; }
python3 - "$WORK/run" <<'PY' || fail "the lockstep plant applied a command beyond its bound"
import csv, json, sys
run = sys.argv[1]
stack = json.load(open(run + "/stack_report.json"))
summary = json.load(open(run + "/summary.json"))
print("stack_report: dropped", stack["dropped_messages"], "stale", stack["stale_commands"],
      "clock", stack["clock"], "; summary: steps", summary["steps"],
      "max_tau_ratio", summary["max_tau_ratio"])
assert stack["clock"] == "lockstep", stack["clock"]
assert stack["dropped_messages"] > 0, "no command dropped"
assert stack["stale_commands"] > 0, "no command replaced by the brake"
assert summary["max_tau_ratio"] <= 1.0 + 1e-9, "a command beyond the plant's bound was applied"
with open(run + "/trace.csv") as f:
    rows = list(csv.DictReader(f))
assert rows, "empty trace"
peak = max(max(abs(float(r["tau0"])), abs(float(r["tau1"]))) for r in rows)
assert peak <= 0.013 * (1 + 1e-9), f"trace holds |tau| = {peak} > 0.013"
PY
grep -q "dropped a command: beyond tau_max" "$WORK/run/plant.console.log" "$WORK"/run/*.log ||
  fail "the plant did not log the refusal"
echo "PASS lockstep plant refuses a command beyond its bound"
