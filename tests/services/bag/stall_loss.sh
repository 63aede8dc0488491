#!/usr/bin/env bash
# The recorder not scheduled for a while (SIGSTOP for STALL_MS, as on a loaded host) during a
# realtime run of the stack at 1 kHz (best-effort topics, no retransmission): whatever it loses,
# it says so. stt-bag info reports losses (gaps in the writers' sequence numbers), and on
# /stt/plant_state at least as many as plant steps (trace.csv) are missing from the bag.
# (How much a stall loses varied from run to run, with either --receive-queue: docs/RECORDING.md,
# "Loss"; so the amount is printed, not checked.)
#   stall_loss.sh DOMAIN [STALL_MS [DURATION_S]]
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
domain=${1:?domain id}
stall_ms=${2:-500}
duration=${3:-5}
: "${STT_BAG_PLANT_STATES:?path of stt_bag_plant_states}"
sed -E "s/^(  duration:).*/\1 $duration/" "$STT_SOURCE_DIR/deploy/scenarios/mobile_robot_2d.yaml" >"$WORK/scenario.yaml"

# run NAME [RECORDER ARGS]: a realtime run recorded into $WORK/NAME/bag, the recorder stopped
# for stall_ms 2 s after the stack is ready; prints "steps missing lost_total lost_plant_state".
run() {
  local name=$1; shift
  mkdir -p "$WORK/$name"
  spawn "$WORK/$name/launch.log" env STT_BIN_DIR="$STT_BIN_DIR" STT_RECORD_ARGS="$*" \
    "$STT_SOURCE_DIR/deploy/launch.sh" "$WORK/scenario.yaml" --realtime --domain "$domain" \
    --out "$WORK/$name/run" --record "$WORK/$name/bag"
  local launch=$SPAWNED_PID deadline=$((SECONDS + 120))
  until [[ -f $WORK/$name/run/stt-plant-sim.ready ]]; do
    kill -0 "$launch" 2>/dev/null || { cat "$WORK/$name/launch.log" >&2; fail "$name: the stack stopped before it was ready"; }
    (( SECONDS > deadline )) && fail "$name: the stack was not ready after 120 s"
    sleep 0.05
  done
  sleep 2
  local recorder
  recorder=$(sed -nE 's/^stt-record pid ([0-9]+)$/\1/p' "$WORK/$name/run/stt-record.ready")
  [[ -n $recorder ]] || fail "$name: no recorder pid in stt-record.ready"
  kill -STOP "$recorder"
  sleep "$(awk -v p="$stall_ms" 'BEGIN { print p / 1000 }')"
  kill -CONT "$recorder"
  kill -0 "$launch" 2>/dev/null || fail "$name: the run ended before the stall was over: lengthen DURATION_S"
  local rc=0; wait_pid "$launch" 300 || rc=$?
  (( rc == EXIT_TASK_MET || rc == EXIT_TASK_NOT_MET )) ||
    { cat "$WORK/$name/launch.log" >&2; fail "$name: launch.sh exited with $rc ($(exit_name "$rc"))"; }
  "$STT_BIN_DIR/stt-bag" info "$WORK/$name/bag" >"$WORK/$name/info.txt" || fail "$name: stt-bag info failed"
  "$STT_BAG_PLANT_STATES" "$WORK/$name/bag" >"$WORK/$name/states.csv" || fail "$name: plant states do not decode"
  python3 - "$WORK/$name/run/trace.csv" "$WORK/$name/states.csv" "$WORK/$name/info.txt" <<'PY'
import re, sys
steps = sum(1 for _ in open(sys.argv[1])) - 1
seqs = {int(l.split(",")[0]) for l in open(sys.argv[2]) if l.strip()}
info = open(sys.argv[3]).read()
total = re.search(r"^Lost: +(\d+) ", info, re.M)
plant = re.search(r"Topic: /stt/plant_state \|.*\| Lost: (\d+)$", info, re.M)
assert total and plant, "stt-bag info reports no losses:\n" + info
print(steps, sum(1 for k in range(steps) if k not in seqs), total.group(1), plant.group(1))
PY
}

read -r steps missing lost plant_lost < <(run default) || fail "recorded run"
echo "stopped ${stall_ms} ms: $missing of $steps plant steps missing; the recorder reports $lost lost ($plant_lost of /stt/plant_state)"
(( plant_lost >= missing )) || fail "the recorder reports $plant_lost lost plant states, $missing plant steps are missing"
echo "PASS a ${stall_ms} ms recorder stall: every missing plant step reported lost"
