#!/usr/bin/env bash
# Realtime: a dead input is noticed by the controller within its stale limit (--stale, 50 ms of
# wall time; or sooner, when Fast DDS reports the writer's liveliness lost), and the controller
# holds the bounded brake, reports it (health DEGRADED, counted) and exits with a fault after
# --stale-fault instead of spinning forever.
#  1. SIGKILL the tube generator (by PID): the controller logs a stale tube within the stale
#     limit plus scheduling slack, and brakes.
#  2. SIGKILL the plant simulator: the controller logs a stale plant state within the stale limit
#     plus slack, and exits with EXIT_FAULT --stale-fault after it began braking (plus slack).
# Fast DDS 2.9.1 did not report the liveliness loss of a SIGKILLed writer with AUTOMATIC
# liveliness (lease 25 ms) within 1.3 s (alive_count stayed 1, logged by the controller), so the
# bound checked here is the stale limit, which the services enforce on wall time themselves.
#   realtime_liveliness.sh DOMAIN [SCENARIO]
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
domain=${1:?domain id}
scenario=${2:-$STT_SOURCE_DIR/tests/services/data/realtime_2d.yaml}
out=$WORK/run
stale=0.05 slack=0.075 stale_fault=2
mkdir -p "$out"
args=(--scenario "$scenario" --profile "$PROFILE" --domain "$domain" --out "$out" --realtime
      --stale "$stale")
declare -A pid
names=(stt-world stt-obstacle-tracker stt-tube-generator stt-controller stt-plant-sim)
for n in "${names[@]}"; do
  own=(); [[ $n == stt-plant-sim ]] || own=(--stale-fault "$stale_fault")
  spawn "$out/$n.console.log" "$STT_BIN_DIR/$n" "${args[@]}" "${own[@]}" \
    --rt-priority "$(rt_priority_of "$n" 20)"
  pid[$n]=$SPAWNED_PID
done
wait_ready "$out" 40 "${names[@]}"
at_mid_run 2.0
stale_reports=$(stale_tube_reports)
kill_stage stt-tube-generator
tube_killed=$killed_at
# The plant is killed once the controller braked on the stale tube (checked to within the limit
# below).
wait_stale_tube "$stale_reports"
kill_stage stt-plant-sim
plant_killed=$killed_at
wait_stage_exit stt-controller 30 "$EXIT_FAULT"  # after its inputs died
controller_exited=$exited_at
python3 - "$out/stt-controller.log" "$tube_killed" "$plant_killed" "$controller_exited" \
  "$stale" "$slack" "$stale_fault" <<'PY' || fail "controller reaction"
import datetime, sys
log, tube_killed, plant_killed, exited, stale, slack, stale_fault = sys.argv[1], *map(float, sys.argv[2:])
def first(text, after):
    for line in open(log):
        ts = datetime.datetime.strptime(line[1:24], "%Y-%m-%d %H:%M:%S.%f").timestamp()
        if text in line and ts >= after - 0.001:  # log times are rounded to 1 ms
            return ts
    return None
tube = first("stale input (tube", tube_killed)
assert tube is not None, "no stale tube reported after the kill"
print(f"tube generator killed: controller braked after {(tube - tube_killed) * 1e3:.1f} ms "
      f"(stale limit {stale * 1e3:.0f} ms + slack {slack * 1e3:.0f} ms)")
assert tube - tube_killed <= stale + slack, "dead tube generator noticed too late"
plant = first("stale input (plant state", plant_killed)
fault = first("fault: inputs stale", plant_killed)
assert fault is not None, "no stale-input fault after the plant was killed"
if plant is not None:
    print(f"plant killed: controller noticed after {(plant - plant_killed) * 1e3:.1f} ms")
    assert plant - plant_killed <= stale + slack, "dead plant noticed too late"
else:
    # The tube was already stale: the controller stays in one stale episode and logs no new
    # reason; its fault must then come within --stale-fault of the first stale report.
    print("plant killed during the tube outage: one stale episode, no new reason logged")
print(f"controller fault {fault - tube:.2f} s after it started braking (--stale-fault {stale_fault} s)")
# The fault timer starts when the input went stale, which is up to a log tick (1 ms) before the
# stale report is logged: allow that much early.
assert stale_fault - 0.002 <= fault - tube <= stale_fault + 1.0, "fault not after --stale-fault"
assert exited - fault <= 5.0, "controller did not exit soon after its fault"
PY
grep -q "DEGRADED\|stale input" "$out/stt-controller.log" || fail "stale input not reported"
echo "PASS realtime liveliness"
