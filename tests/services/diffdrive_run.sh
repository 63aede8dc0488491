#!/usr/bin/env bash
# The stack drives the Bullet differential-drive robot through the bridge (docs/BRIDGE.md):
# deploy/launch.sh SCENARIO --plant diffdrive-sim --realtime, with stt-world as the obstacle source.
# The run must end reached (the control point and the tube settled in the target), the control
# point never outside the tube (checked by the bridge against every tube sample of its own state),
# and the chassis never in contact with an obstacle (Bullet contact test in stt-diffdrive-sim).
#   diffdrive_run.sh DOMAIN [SCENARIO]
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
domain=${1:?domain id}
scenario=${2:-$STT_SOURCE_DIR/deploy/scenarios/mobile_robot_2d_diffdrive.yaml}
spawn "$WORK/launch.log" env STT_BIN_DIR="$STT_BIN_DIR" "$STT_SOURCE_DIR/deploy/launch.sh" \
  "$scenario" --plant diffdrive-sim --realtime --out "$WORK/run" --domain "$domain"
rc=0; wait_pid "$SPAWNED_PID" 600 || rc=$?
cat "$WORK/launch.log"
(( rc == 124 )) && fail "launch.sh timed out"
(( rc == EXIT_TASK_MET )) || { tail -n 5 "$WORK"/run/*.log >&2; fail "launch.sh exited with $rc ($(exit_name "$rc"))"; }
python3 - "$WORK/run/stt-diffdrive-bridge.json" "$WORK/run/stt-diffdrive-sim.json" <<'PY' || fail "the run did not meet the task"
import json, sys
b = json.load(open(sys.argv[1])); s = json.load(open(sys.argv[2]))
print("bridge:", b); print("robot:", s)
assert b["reached"], "not reached"
assert b["tubes_checked"] > 100, "too few tube samples checked"
assert b["tube_exits"] == 0, "control point left the tube"
assert s["contacts"] == 0, "chassis touched an obstacle"
PY
echo "PASS diffdrive run"
