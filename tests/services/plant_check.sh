#!/usr/bin/env bash
# stt-plant-check (the contract's conformance check, docs/BRIDGE.md) passes against both plants:
# the simulator stt-plant-sim, and stt-diffdrive-bridge with the Bullet robot behind it.
#   plant_check.sh DOMAIN
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
domain=${1:?domain id}
check() {  # check NAME SCENARIO PLANT...
  local name=$1 scenario=$2; shift 2
  local out=$WORK/$name args
  mkdir -p "$out"
  args=(--scenario "$scenario" --profile "$PROFILE" --domain "$domain" --out "$out" --realtime)
  for p in "$@"; do spawn "$out/$p.console.log" "$STT_BIN_DIR/$p" "${args[@]}"; done
  spawn "$out/check.log" "$STT_BIN_DIR/stt-plant-check" "${args[@]}"
  local rc=0; wait_pid "$SPAWNED_PID" 120 || rc=$?
  echo "--- stt-plant-check against $name (exit $rc)"
  grep -E "^(PASS|FAIL|NOT MET)" "$out/check.log"
  (( rc == 0 )) || { tail -n 5 "$out"/*.log >&2; fail "stt-plant-check against $name exited $rc"; }
  reap_all
}
check simulator "$STT_SOURCE_DIR/tests/services/data/realtime_2d.yaml" stt-plant-sim
check diffdrive "$STT_SOURCE_DIR/deploy/scenarios/mobile_robot_2d_diffdrive.yaml" \
  stt-diffdrive-sim stt-diffdrive-bridge
grep -q "^PASS  rejects commands from an unexpected writer" "$WORK/diffdrive/check.log" ||
  fail "the diff-drive bridge accepted commands from an unexpected writer"
echo "PASS plant check"
