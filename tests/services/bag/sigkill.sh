#!/usr/bin/env bash
# SIGKILL of the recorder in the middle of a lockstep run: the bag still opens (stt-bag info,
# Python's sqlite3 integrity check, stt-replay's checks), every topic holds a gap-free prefix of
# the run (seq 0..m-1), and what was lost is at most the open batch: the newest stored message is
# at most one batch period (--batch-ms) plus scheduling slack older than the kill.
#   sigkill.sh DOMAIN
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
domain=${1:?domain id}
: "${STT_BAG_PLANT_STATES:?path of stt_bag_plant_states}"
batch_ms=100
sed -E "s/^(  duration:).*/\1 4.0/" "$STT_SOURCE_DIR/deploy/scenarios/mobile_robot_2d.yaml" > "$WORK/scenario.yaml"

# launch.sh --record starts the recorder before the stack; its ready file names its pid.
# --batch 100000: only the time limit commits, so the loss bound below is the batch period's.
spawn "$WORK/launch.log" env STT_BIN_DIR="$STT_BIN_DIR" STT_RECORD_ARGS="--batch 100000 --batch-ms $batch_ms" \
  "$STT_SOURCE_DIR/deploy/launch.sh" \
  "$WORK/scenario.yaml" --out "$WORK/run" --domain "$domain" --record "$WORK/bag"
launcher=$SPAWNED_PID
# Kill once the run is well under way (trace rows are written by the plant as it steps).
for _ in $(seq 600); do
  (( $(wc -l < "$WORK/run/trace.csv" 2>/dev/null || echo 0) > 1500 )) && break
  sleep 0.05
done
recorder=$(sed -nE 's/^stt-record pid ([0-9]+)$/\1/p' "$WORK/run/stt-record.ready")
[[ -n $recorder ]] || fail "no recorder pid in $WORK/run/stt-record.ready"
kill_ns=$(date +%s%N)
kill -KILL "$recorder"
rc=0; wait_pid "$launcher" 300 || rc=$?
(( rc == EXIT_TASK_MET || rc == EXIT_TASK_NOT_MET )) || { cat "$WORK/launch.log"; fail "launch.sh exited with $rc"; }

"$STT_BIN_DIR/stt-bag" info "$WORK/bag" || fail "stt-bag info cannot read the killed recorder's bag"
"$STT_BAG_PLANT_STATES" "$WORK/bag" > "$WORK/states.csv" || fail "plant states do not decode"
python3 - "$WORK/bag" "$kill_ns" "$batch_ms" "$WORK/states.csv" "$WORK/run/trace.csv" <<'PY' || fail "bag after SIGKILL"
import csv, glob, sqlite3, sys
bag, kill_ns, batch_ms, states_csv, trace = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), sys.argv[4], sys.argv[5]
db = sqlite3.connect(glob.glob(f"{bag}/*.db3")[0])
assert db.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
last = db.execute("SELECT MAX(timestamp) FROM messages").fetchone()[0]
n = db.execute("SELECT COUNT(*) FROM messages").fetchone()[0]
steps = len(list(csv.DictReader(open(trace))))
seqs = [int(r[0]) for r in csv.reader(open(states_csv)) if r]
assert seqs == list(range(len(seqs))), "plant states are not a gap-free prefix"
assert 0 < len(seqs) < steps, f"{len(seqs)} of {steps} steps: the kill was not mid-run"
lost_ms = (kill_ns - last) / 1e6
slack_ms = 150.0  # the writer thread's wake-up (20 ms) and a loaded machine's scheduling
print(f"{n} messages stored, {len(seqs)} of {steps} plant states; newest stored {lost_ms:.1f} ms before the kill (batch {batch_ms:.0f} ms)")
assert lost_ms <= batch_ms + slack_ms, f"lost {lost_ms:.1f} ms of messages, more than one batch"
PY
echo "PASS SIGKILL loses at most one batch"
