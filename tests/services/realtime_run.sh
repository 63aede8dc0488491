#!/usr/bin/env bash
# Realtime run of the 2-D case through launch.sh, held to the lockstep run's guarantees: the task
# is met with the certificate monitor reporting no exceedance (exit EXIT_TASK_MET), and the peak
# |tau|/tau_max and max |eps_v,i| stay below 1 and within FACTOR of the lockstep run's (stt-sim
# on the same scenario: the in-process lockstep loop, whose trace the lockstep stack reproduces
# bit for bit, tests/services/lockstep_equality.sh).
# The stack runs with launch.sh --rt-priority 20 (SCHED_FIFO, the plant and the controller at 21,
# granted inside the test's guard): on a loaded
# shared host normal scheduling starves the 1 kHz loops for tens of ms (docs/BENCHMARKS.md).
#   realtime_run.sh DOMAIN [SCENARIO [FACTOR]]
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
domain=${1:?domain id}
scenario=${2:-$STT_SOURCE_DIR/tests/services/data/realtime_2d.yaml}
factor=${3:-2}
"$STT_BIN_DIR/stt-sim" "$scenario" --quiet --trace-every 100 --out "$WORK/lockstep" \
  >"$WORK/stt-sim.log" 2>&1 || { cat "$WORK/stt-sim.log"; fail "lockstep reference (stt-sim) did not meet the task"; }
spawn "$WORK/launch.log" env STT_BIN_DIR="$STT_BIN_DIR" "$STT_SOURCE_DIR/deploy/launch.sh" \
  "$scenario" --realtime --rt-priority 20 --out "$WORK/rt" --domain "$domain"
rc=0; wait_pid "$SPAWNED_PID" 900 || rc=$?
cat "$WORK/launch.log"
grep -h "scheduling" "$WORK"/rt/*.log | sed "s/^\[[^]]*\] //" | sort | uniq -c  # SCHED_FIFO or not
(( rc == 124 )) && fail "realtime run timed out"
python3 - "$WORK/lockstep/summary.json" "$WORK/rt/summary.json" "$WORK/rt/stack_report.json" \
  "$factor" <<'PY' || fail "realtime run not within the lockstep run's bounds"
import json, sys
ls, rt = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
report, factor = json.load(open(sys.argv[3])), float(sys.argv[4])
print(f"{'':28s} {'lockstep':>10s} {'realtime':>10s} {'ratio':>7s}")
ok = True
for key, name in (("max_tau_ratio", "peak |tau|/tau_max"), ("max_funnel_ratio", "max |eps_v,i|")):
    a, b = ls[key], rt[key]
    within = b < 1.0 and b <= factor * a
    ok &= within
    print(f"{name:28s} {a:10.4f} {b:10.4f} {b / a:7.2f}  {'ok' if within else f'NOT < 1 and <= {factor} x lockstep'}")
exceeded = {k: v["exceedances"] for k, v in rt["certificate"].items()
            if isinstance(v, dict) and v.get("judged", True) and v.get("exceedances", 0)}
print("realtime: reached", rt["reached"], "tube exits", rt["tube_exits"], "collisions",
      rt["collisions"], "flagged commands", rt["flagged_commands"], "unmet", rt["unmet"])
print("certificate exceedances (judged):", exceeded or "none")
print("stack report: stale commands", report.get("stale_commands"), "faults", report.get("faults"),
      "latency_us", {k: report.get("latency_us", {}).get(k) for k in ("count", "p50", "p99")})
ok &= not exceeded and rt["task_met"] and rt["tube_exits"] == 0 and rt["collisions"] == 0
if not ok:  # what the stages saw: the stale episodes and faults they reported
    for entry in report.get("fault_log", [])[:20]: print("  fault log:", entry)
sys.exit(0 if ok else 1)
PY
(( rc == EXIT_TASK_MET )) || { tail -n 5 "$WORK"/rt/*.log >&2; fail "realtime run exited $rc ($(exit_name "$rc"))"; }
no_command_beyond_bound "$WORK/rt"
echo "PASS realtime run"
