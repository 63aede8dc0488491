#!/usr/bin/env bash
# The stack drives the Bullet differential-drive robot through the bridge (docs/BRIDGE.md):
# deploy/launch.sh SCENARIO --plant diffdrive-sim --realtime, with stt-world as the obstacle source.
# The run must end reached (the control point and the tube settled in the target), the control
# point never outside the tube (checked by the bridge against every tube sample of its own state),
# and the chassis never in contact with an obstacle (Bullet contact test in stt-diffdrive-sim).
# With FAULTS_PERIOD_S, the robot injects odometry faults every that many seconds
# (stt-diffdrive-sim --odom-faults): a 100 ms dropout, a sample back in time and a jump. The run
# must still meet the task, the bridge must reject the two bad samples (each kind seen at least
# once) and nothing else: the sample after a dropout is accepted.
#   diffdrive_run.sh DOMAIN [SCENARIO [FAULTS_PERIOD_S]]
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
domain=${1:?domain id}
scenario=${2:-$STT_SOURCE_DIR/deploy/scenarios/mobile_robot_2d_diffdrive.yaml}
faults=${3:-0}
spawn "$WORK/launch.log" env STT_BIN_DIR="$STT_BIN_DIR" STT_DIFFDRIVE_SIM_ARGS="--odom-faults $faults" \
  "$STT_SOURCE_DIR/deploy/launch.sh" "$scenario" --plant diffdrive-sim --realtime --out "$WORK/run" \
  --domain "$domain"
rc=0; wait_pid "$SPAWNED_PID" 600 || rc=$?
cat "$WORK/launch.log"
(( rc == 124 )) && fail "launch.sh timed out"
(( rc == EXIT_TASK_MET )) || { tail -n 5 "$WORK"/run/*.log >&2; fail "launch.sh exited with $rc ($(exit_name "$rc"))"; }
python3 - "$WORK/run/stt-diffdrive-bridge.json" "$WORK/run/stt-diffdrive-sim.json" \
  "$WORK/run/stt-diffdrive-bridge.log" "$faults" <<'PY' || fail "the run did not meet the task"
import json, sys
b = json.load(open(sys.argv[1])); s = json.load(open(sys.argv[2]))
log = open(sys.argv[3]).read(); faults = float(sys.argv[4])
print("bridge:", b); print("robot:", s)
assert b["reached"], "not reached"
assert b["tubes_checked"] > 100, "too few tube samples checked"
assert b["tube_exits"] == 0, "control point left the tube"
# The bridge's verdict is the run's (stt/run.hpp JudgeRun), written by nlohmann-json.
assert b["outcome"] == "task_met" and b["unmet"] == [], f"bridge verdict {b['outcome']}: {b['unmet']}"
assert 0 < b["max_tau_ratio"] <= 1 + 1e-9, "controller's |tau|/tau_max out of (0, 1]"
assert s["contacts"] == 0, "chassis touched an obstacle"
back = log.count("odometry rejected (time not after the previous sample)")
jumps = log.count("odometry rejected (position jump)")
print(f"rejected: {back} back in time, {jumps} jumps")
if faults > 0:
    assert s["injected_odom_dropouts"] >= 2, "too few dropouts injected"
    assert 1 <= back <= s["injected_odom_back_in_time"], "samples back in time not rejected"
    assert 1 <= jumps <= s["injected_odom_jumps"], "jumps not rejected"
    assert b["odom_rejected"] == back + jumps, "odometry rejected for another reason"
else:
    assert b["odom_rejected"] == 0, "odometry of a clean run rejected"
PY
echo "PASS diffdrive run"
