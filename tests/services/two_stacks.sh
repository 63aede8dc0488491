#!/usr/bin/env bash
# Two stacks on one machine, on the same DDS domain at the same time, with different scenarios
# (docs/FAULTS.md): each deploy/launch.sh picks its own partition, so neither sees the other's
# samples: both lockstep traces equal their stt-sim traces, both runs use different partitions,
# and no reader of either run rejected a sample of a foreign writer (the writer check).
#   two_stacks.sh DOMAIN
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
domain=${1:?domain id}
data=$STT_SOURCE_DIR/tests/services/data
# A: the short 2-D run (1.5 s). B: the short realtime scenario run in lockstep over 2 s (other
# start, target and obstacles: any crossed sample shows in the trace).
cp "$data/lockstep_short.yaml" "$WORK/a.yaml"
sed -E -e 's/^(  duration:).*/\1 2.0/' -e 's/^(  clock:).*/\1 lockstep/' "$data/realtime_short.yaml" \
  > "$WORK/b.yaml"
for run in a b; do
  spawn "$WORK/sim_$run.log" "$STT_BIN_DIR/stt-sim" "$WORK/$run.yaml" --out "$WORK/sim_$run" --quiet
  rc=0; wait_pid "$SPAWNED_PID" 120 || rc=$?
  (( rc == EXIT_TASK_MET || rc == EXIT_TASK_NOT_MET )) || fail "stt-sim $run exited $rc ($(exit_name "$rc"))"
done

declare -A launcher
for run in a b; do
  spawn "$WORK/launch_$run.log" env STT_BIN_DIR="$STT_BIN_DIR" "$STT_SOURCE_DIR/deploy/launch.sh" \
    "$WORK/$run.yaml" --out "$WORK/dds_$run" --domain "$domain"
  launcher[$run]=$SPAWNED_PID
done
for run in a b; do
  rc=0; wait_pid "${launcher[$run]}" 300 || rc=$?
  cat "$WORK/launch_$run.log"
  (( rc == 124 )) && fail "launch.sh $run timed out"
  (( rc == EXIT_TASK_MET || rc == EXIT_TASK_NOT_MET )) ||
    { tail -n 5 "$WORK/dds_$run"/*.log >&2; fail "launch.sh $run exited $rc ($(exit_name "$rc"))"; }
done

partition() { sed -nE "s/.*partition '([^']*)'.*/\1/p" "$WORK/dds_$1/stt-plant-sim.log" | head -n 1; }
pa=$(partition a) pb=$(partition b)
[[ -n $pa && -n $pb && $pa != "$pb" ]] || fail "the runs' partitions are not distinct: '$pa' and '$pb'"
for run in a b; do
  for n in stt-world stt-obstacle-tracker stt-tube-generator stt-controller stt-plant-sim; do
    [[ $(sed -nE "s/.*partition '([^']*)'.*/\1/p" "$WORK/dds_$run/$n.log" | head -n 1) == "$(partition "$run")" ]] ||
      fail "$n of run $run is not in its run's partition"
  done
  if grep -h "rejected" "$WORK/dds_$run"/*.log; then fail "run $run rejected samples of another writer"; fi
  python3 "$(dirname "${BASH_SOURCE[0]}")/compare_runs.py" "$WORK/sim_$run" "$WORK/dds_$run" ||
    fail "run $run: trace differs from stt-sim's"
done
echo "PASS two stacks on domain $domain: partitions $pa and $pb, both traces equal stt-sim's"
