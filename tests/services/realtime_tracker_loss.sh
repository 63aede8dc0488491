#!/usr/bin/env bash
# Realtime: a dead obstacle tracker is noticed by the tube generator, which makes no tube from its
# stale estimates (no avoidance claim rests on them), reports it, and gives up after
# --stale-fault; the controller brakes without a tube (docs/FAULTS.md).
#  1. Start the four processes by hand (no launch.sh: nothing restarts the tracker), each stage
#     with --stale-fault 2 s.
#  2. SIGKILL the tracker (by PID) 3 s into the run.
#  3. The tube generator logs stale obstacle estimates (after the plant-state gap the kill may
#     cause, see docs/FAULTS.md), publishes health DEGRADED naming them, and exits with EXIT_FAULT
#     --stale-fault after its inputs were last fresh (plus slack), naming the estimates; it made
#     no tube after the kill beyond the stale limit; the controller logs a stale tube and brakes.
#  4. The plant is stopped by the test (SIGTERM); its stack_report.json names the tube generator's
#     degraded state in health_log.
#   realtime_tracker_loss.sh DOMAIN [SCENARIO]
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
domain=${1:?domain id}
scenario=${2:-$STT_SOURCE_DIR/tests/services/data/realtime_short.yaml}
out=$WORK/run
stale=0.05 stale_fault=2
mkdir -p "$out"
args=(--scenario "$scenario" --profile "$PROFILE" --domain "$domain" --out "$out" --realtime
      --stale "$stale" --timeout 30)
declare -A pid
names=(stt-world stt-obstacle-tracker stt-tube-generator stt-controller stt-plant-sim)
for n in "${names[@]}"; do
  own=(); [[ $n == stt-plant-sim ]] || own=(--stale-fault "$stale_fault")
  spawn "$out/$n.console.log" "$STT_BIN_DIR/$n" "${args[@]}" "${own[@]}"
  pid[$n]=$SPAWNED_PID
done
wait_ready "$out" 60 "${names[@]}"
at_mid_run 2.0
wait_until 20 grep -q "inputs fresh: tube published" "$out/stt-tube-generator.log" || fail "no tube before the kill"
stale_reports=$(stale_tube_reports)
kill_stage stt-obstacle-tracker
killed=$killed_at
# The tube generator gives up --stale-fault after its inputs were last fresh; a loaded machine
# may add seconds (the plant-state gap after the kill, scheduling), never a hang.
wait_stage_exit stt-tube-generator 30 "$EXIT_FAULT"  # gave up after the tracker died
exited=$exited_at
# The controller's tube is gone too: once it reported it, end the plant (it owns the outputs).
wait_stale_tube "$stale_reports"
kill -TERM "${pid[stt-plant-sim]}" 2>/dev/null
wait_pid "${pid[stt-plant-sim]}" 30 >/dev/null
[[ -f $out/stack_report.json ]] || fail "the plant wrote no stack_report.json"
python3 - "$out" "$killed" "$exited" "$stale" "$stale_fault" <<'PY' || fail "tube generator reaction"
import datetime, json, re, sys
out, killed, exited, stale, stale_fault = sys.argv[1], *map(float, sys.argv[2:])
def lines(name):
    for line in open(f"{out}/{name}.log"):
        yield datetime.datetime.strptime(line[1:24], "%Y-%m-%d %H:%M:%S.%f").timestamp(), line
def first(name, text, after):
    return next((ts for ts, line in lines(name) if text in line and ts >= after - 0.001), None)

est = first("stt-tube-generator", "stale input (obstacle estimates", killed)
assert est is not None, "the tube generator did not report the tracker's estimates stale"
stale_at = first("stt-tube-generator", "stale input (", killed)
print(f"tracker killed: tube generator stale after {(stale_at - killed) * 1e3:.1f} ms, "
      f"naming the estimates after {(est - killed) * 1e3:.1f} ms")
fault = [(ts, line) for ts, line in lines("stt-tube-generator") if "fault: inputs stale" in line]
# The fault names the reason now and the one that began the episode (the estimates; a plant-state
# gap on a loaded machine may be the reason now).
assert fault and "obstacle estimates" in fault[0][1], f"fault does not name the estimates: {fault}"
print(f"tube generator fault {fault[0][0] - stale_at:.2f} s after it went stale "
      f"(--stale-fault {stale_fault} s): {fault[0][1].strip()[26:]}")
# The limit counts from the last fresh pass, at most a supervision period (--stale / 2) before
# the first stale one.
assert stale_fault - 0.1 <= fault[0][0] - stale_at, "fault before --stale-fault"
assert exited - fault[0][0] <= 5.0, "the tube generator did not exit soon after its fault"
# No tube after the kill beyond the stale limit: the last "inputs fresh" before the fault is
# before the kill (the generator never went fresh on the dead tracker's estimates).
fresh_after = first("stt-tube-generator", "inputs fresh: tube published", killed)
assert fresh_after is None, "the tube generator published tubes again without a tracker"
assert first("stt-controller", "stale input (tube", killed) is not None, \
    "the controller did not brake without a tube"
r = json.load(open(f"{out}/stack_report.json"))
named = [h for h in r["health_log"]
         if h.startswith("stt-tube-generator ") and "obstacle estimates" in h]
assert named, f"health_log does not name the tube generator's estimates: {r['health_log']}"
print("health_log:", named)
ages = [re.search(r"estimates age at use: max ([0-9.]+) s \(limit --estimates-age ([0-9.]+) s", l)
        for _, l in lines("stt-tube-generator")]
ages = [(float(m.group(1)), float(m.group(2))) for m in ages if m]
assert ages and all(u <= l for u, l in ages), f"estimates age at use: {ages}"
print(f"estimates age at use: max {ages[0][0]} s (limit {ages[0][1]} s)")
PY
no_command_beyond_bound "$out"
echo "PASS realtime tracker loss"
