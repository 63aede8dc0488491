#!/usr/bin/env bash
# A lossy network (docs/FAULTS.md): the stack over UDP only (deploy/profiles/lossy_udp.xml)
# through Fast DDS's test UDPv4 transport dropping PERCENT% of the DATA submessages every process
# sends (STT_DDS_LOSSY_UDP_DROP_PERCENT).
#   lossy_network.sh DOMAIN PERCENT lockstep: reliable QoS retransmits; the trace and summary
#     equal stt-sim's to the last bit (compare_runs.py).
#   lossy_network.sh DOMAIN PERCENT realtime [SCENARIO]: best effort loses samples, the zero-order
#     hold covers them; the 2-D case still meets its task with zero tube exits, collisions and
#     input violations (under loss or load the funnel is not guaranteed: lib.sh degraded_realtime_outcome_ok).
# Each process must log the lossy transport (a run that silently used shared memory or the plain
# UDP transport would prove nothing).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
domain=${1:?domain id}
percent=${2:?drop percentage}
mode=${3:?lockstep or realtime}
profile=$STT_SOURCE_DIR/deploy/profiles/lossy_udp.xml
if [[ $mode == lockstep ]]; then
  scenario=${4:-$STT_SOURCE_DIR/tests/services/data/lockstep_short.yaml}
  spawn "$WORK/sim.log" "$STT_BIN_DIR/stt-sim" "$scenario" --out "$WORK/sim" --quiet
  rc=0; wait_pid "$SPAWNED_PID" 300 || rc=$?
  (( rc == EXIT_TASK_MET || rc == EXIT_TASK_NOT_MET )) || fail "stt-sim exited $rc ($(exit_name "$rc"))"
  args=()
else
  scenario=${4:-$STT_SOURCE_DIR/tests/services/data/realtime_2d.yaml}
  args=(--realtime)
fi
start=$SECONDS
spawn "$WORK/launch.log" env STT_BIN_DIR="$STT_BIN_DIR" STT_DDS_LOSSY_UDP_DROP_PERCENT="$percent" \
  "$STT_SOURCE_DIR/deploy/launch.sh" "$scenario" "${args[@]}" --profile "$profile" \
  --out "$WORK/dds" --domain "$domain"
rc=0; wait_pid "$SPAWNED_PID" 900 || rc=$?
cat "$WORK/launch.log"
(( rc == 124 )) && fail "launch.sh timed out"
for n in stt-world stt-obstacle-tracker stt-tube-generator stt-controller stt-plant-sim; do
  grep -q "LOSSY test UDP transport dropping $percent% of DATA submessages" "$WORK/dds/$n.log" ||
    fail "$n did not use the lossy transport"
done
if [[ $mode == lockstep ]]; then
  (( rc == EXIT_TASK_MET || rc == EXIT_TASK_NOT_MET )) ||
    { tail -n 5 "$WORK"/dds/*.log >&2; fail "launch.sh exited $rc ($(exit_name "$rc"))"; }
  python3 "$(dirname "${BASH_SOURCE[0]}")/compare_runs.py" "$WORK/sim" "$WORK/dds" ||
    fail "trace differs from stt-sim's at $percent% loss"
else
  cat "$WORK/dds/summary.json"
  degraded_realtime_outcome_ok "$rc" "$WORK/dds/summary.json" ||
    { tail -n 5 "$WORK"/dds/*.log >&2; fail "realtime run at $percent% loss exited $rc ($(exit_name "$rc"))"; }
  no_command_beyond_bound "$WORK/dds"
fi
echo "PASS lossy network: $mode at $percent% DATA loss, $((SECONDS - start)) s wall, launch.sh exit $rc"
