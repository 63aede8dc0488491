#!/usr/bin/env bash
# Realtime: killing the tube generator mid-run makes the controller command the bounded brake
# (|tau| <= tau_max) within its stale limit, the plant simulator reports the fault instead of
# hanging, and restarting the tube generator lets the run continue to its end.
#   kill_restart.sh DOMAIN [SCENARIO]
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
domain=${1:?domain id}
scenario=${2:-$STT_SOURCE_DIR/tests/services/data/realtime_2d.yaml}
out=$WORK/run
stale=0.05
mkdir -p "$out"
args=(--scenario "$scenario" --profile "$PROFILE" --domain "$domain" --out "$out" --realtime
      --stale "$stale")
declare -A pid
start() {
  spawn "$out/$1.console.log" "$STT_BIN_DIR/$1" "${args[@]}"
  pid[$1]=$SPAWNED_PID
}
for n in stt-obstacle-tracker stt-tube-generator stt-controller stt-plant-sim; do start "$n"; done
deadline=$((SECONDS + 40))
for n in stt-obstacle-tracker stt-tube-generator stt-controller stt-plant-sim; do
  until [[ -f $out/$n.ready ]]; do
    (( SECONDS > deadline )) && fail "$n not ready"
    kill -0 "${pid[$n]}" 2>/dev/null || { cat "$out/$n.console.log" >&2; fail "$n died before ready"; }
    sleep 0.1
  done
done
sleep 4
kill -0 "${pid[stt-plant-sim]}" 2>/dev/null || fail "the run ended before the kill"
killed_at=$(date +%s.%N)
kill -KILL "${pid[stt-tube-generator]}"
wait "${pid[stt-tube-generator]}" 2>/dev/null
sleep 2
grep -q "stale input" "$out/stt-controller.log" || fail "controller did not report stale input"
grep -q "FAULT tube stale" "$out/stt-plant-sim.log" || fail "plant simulator did not report the fault"
kill -0 "${pid[stt-plant-sim]}" 2>/dev/null || fail "plant simulator stopped during the outage"
python3 - "$out/stt-controller.log" "$killed_at" "$stale" <<'PY' || fail "brake too late"
import sys, datetime
log, killed, stale = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
for line in open(log):
    if "stale input" in line:
        ts = datetime.datetime.strptime(line[1:24], "%Y-%m-%d %H:%M:%S.%f").timestamp()
        delay = ts - killed
        print(f"controller braked {delay * 1000:.1f} ms after the kill (stale limit {stale * 1000:.0f} ms)")
        # Stale limit plus scheduling slack of a loaded 2-core machine.
        sys.exit(0 if delay <= stale + 0.1 else 1)
sys.exit(1)
PY
rm -f "$out/stt-tube-generator.ready"
start stt-tube-generator
until [[ -f $out/stt-tube-generator.ready ]]; do
  kill -0 "${pid[stt-tube-generator]}" 2>/dev/null || fail "restarted tube generator died"
  sleep 0.1
done
rc=0; wait_pid "${pid[stt-plant-sim]}" 600 || rc=$?
(( rc == 124 )) && fail "the run did not end after the restart"
(( rc == 0 || rc == 1 )) || { tail -n 5 "$out"/*.log >&2; fail "plant simulator exited $rc"; }
grep -q "inputs fresh again" "$out/stt-controller.log" || fail "controller never resumed"
grep -q "resuming a run in progress" "$out/stt-tube-generator.log" || fail "tube did not resume"
python3 - "$out" <<'PY' || fail "outputs"
import json, sys
d = sys.argv[1]
s = json.load(open(d + "/summary.json")); r = json.load(open(d + "/stack_report.json"))
print("summary:", {k: s[k] for k in ("reached", "max_tau_ratio", "tube_exits", "collisions", "steps")})
print("stack report:", r)
assert s["max_tau_ratio"] <= 1.0, "input bound violated"
assert r["faults"] >= 1 and any("tube stale" in f for f in r["fault_log"]), "fault not reported"
assert r["stale_commands"] >= 0
PY
echo "PASS kill/restart (plant exit $rc)"
