#!/usr/bin/env bash
# stt-replay's timed options, each measured from what the replayer publishes. The source bag: the
# test's probe publisher recorded, then its timestamps set to seq x 10 ms (200 samples, 1.99 s).
# Each replay is recorded again by stt-record (receive time) or received by the probe subscriber:
#   --rate 2          the recorded span is half that of --rate 1 (ratio 1.6 to 2.4);
#   --loop            450 samples or more of the 200-sample bag reach the subscriber, in order:
#                     0..199, 0..199, 0..;
#   --remap A:=B      the recording holds the 200 samples under B, nothing under A;
#   --start-offset 0.5 --duration 1.0   exactly seq 50..149 (the window [0.5 s, 1.5 s));
#   --start-paused    nothing received before SIGUSR1, sent 1 s after the replayer said it paused;
#                     then all 200.
#   replay_options.sh DOMAIN
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
domain=${1:?domain id}
: "${STT_BAG_PROBE:?path of stt_bag_probe}"
count=200

# start_recorder BAG [EXTRA...]: stt-record of the probe's domain into BAG, listening on return;
# its PID in $recorder.
start_recorder() {
  local bag=$1; shift
  rm -f "$WORK/record.ready"
  spawn "$WORK/record.$(basename "$bag").log" "$STT_BIN_DIR/stt-record" --out "$bag" \
    --domain "$domain" --profile "$PROFILE" --quiet --ready-file "$WORK/record.ready" "$@"
  recorder=$SPAWNED_PID
  wait_until 20 test -f "$WORK/record.ready" || fail "stt-record not listening within 20 s"
}
stop_recorder() {
  kill -INT "$recorder"
  local rc=0; wait_pid "$recorder" 20 || rc=$?
  (( rc == 0 )) || fail "stt-record exited with $rc"
}
# replay LOG ARGS...: stt-replay of the source bag with ARGS, waiting for its readers; exit 0.
replay() {
  local log=$1; shift
  spawn "$log" "$STT_BIN_DIR/stt-replay" "$WORK/source" --domain "$domain" --profile "$PROFILE" \
    --wait-readers 20 --quiet "$@"
  local rc=0; wait_pid "$SPAWNED_PID" 60 || rc=$?
  cat "$log"
  (( rc == 0 )) || fail "stt-replay $* exited with $rc"
}
# probe_rows BAG TOPIC: "seq receive_ns" of each recorded probe sample on TOPIC, in order.
probe_rows() {
  python3 - "$1" "$2" <<'PY'
import glob, sqlite3, struct, sys
db = sqlite3.connect(glob.glob(f"{sys.argv[1]}/*.db3")[0])
for ts, data in db.execute("SELECT m.timestamp, m.data FROM messages m JOIN topics t "
                           "ON t.id = m.topic_id WHERE t.name = ? ORDER BY m.timestamp, m.id",
                           (sys.argv[2],)):
    print(struct.unpack_from("<q", data, 4)[0], ts)  # seq: the first field, little-endian CDR
PY
}

# The source bag.
start_recorder "$WORK/source" --topics /stt_test/probe
spawn "$WORK/pub.log" "$STT_BAG_PROBE" pub "$domain" "$count"
rc=0; wait_pid "$SPAWNED_PID" 60 || rc=$?
(( rc == 0 )) || { cat "$WORK/pub.log"; fail "probe publisher exited with $rc"; }
stop_recorder
python3 - "$WORK/source" "$count" <<'PY' || fail "source bag"
import glob, sqlite3, struct, sys
db = sqlite3.connect(glob.glob(f"{sys.argv[1]}/*.db3")[0])
rows = db.execute("SELECT id, timestamp, data FROM messages ORDER BY timestamp, id").fetchall()
assert len(rows) == int(sys.argv[2]), f"{len(rows)} probe samples recorded"
base = rows[0][1]
for mid, _, data in rows:
    seq = struct.unpack_from("<q", data, 4)[0]
    db.execute("UPDATE messages SET timestamp = ? WHERE id = ?", (base + seq * 10_000_000, mid))
db.commit()
print(f"source bag: {len(rows)} samples, 10 ms apart")
PY

# --rate: the span of the received samples at rate 1 and 2.
for rate in 1 2; do
  start_recorder "$WORK/rate$rate" --topics /stt_test/probe
  replay "$WORK/replay_rate$rate.log" --rate "$rate"
  stop_recorder
  probe_rows "$WORK/rate$rate" /stt_test/probe > "$WORK/rate$rate.txt"
done
python3 - "$WORK/rate1.txt" "$WORK/rate2.txt" "$count" <<'PY' || fail "--rate 2 does not halve the replay's duration"
import sys
def span(path):
    rows = [list(map(int, l.split())) for l in open(path)]
    assert [s for s, _ in rows] == list(range(int(sys.argv[3]))), f"{path}: not every sample in order"
    return (rows[-1][1] - rows[0][1]) / 1e9
one, two = span(sys.argv[1]), span(sys.argv[2])
print(f"--rate: span {one:.3f} s at rate 1, {two:.3f} s at rate 2 (bag 1.99 s), ratio {one / two:.2f}")
assert 1.6 <= one / two <= 2.4 and 0.6 <= two <= 1.5
PY

# --loop: more samples than the bag holds, in the bag's order each time.
spawn "$WORK/sub_loop.log" "$STT_BAG_PROBE" sub "$domain" 450
sub=$SPAWNED_PID
spawn "$WORK/replay_loop.log" "$STT_BIN_DIR/stt-replay" "$WORK/source" --domain "$domain" \
  --profile "$PROFILE" --wait-readers 20 --quiet --loop --rate 4
looping=$SPAWNED_PID
# The subscriber stops once it has 450 (it may take a few more in its last batch) or after 20 s.
wait_pid "$sub" 30 >/dev/null
kill -INT "$looping"
wait_pid "$looping" 20 >/dev/null
python3 - "$WORK/sub_loop.log" "$count" <<'PY' || fail "--loop: not 450 samples in the bag's order from a $count-sample bag"
import sys
seqs = [int(l.split(",")[0]) for l in open(sys.argv[1]) if l[0].isdigit()]
n = int(sys.argv[2])
print(f"--loop: {len(seqs)} samples received")
assert len(seqs) >= 450 and seqs == (list(range(n)) * 3)[:len(seqs)], seqs[n - 2:n + 2]
print("--loop: seq 0..199, 0..199, 0..")
PY

# --remap: the samples under the new name only.
start_recorder "$WORK/remap" --topics /stt_test/probe /stt_test/renamed
replay "$WORK/replay_remap.log" --rate 4 --remap /stt_test/probe:=/stt_test/renamed
stop_recorder
"$STT_BIN_DIR/stt-bag" info "$WORK/remap" | tee "$WORK/remap.txt"
grep -q "Topic: /stt_test/renamed | Type: stt_test/msg/Probe | Count: $count |" "$WORK/remap.txt" ||
  fail "--remap: the samples are not under /stt_test/renamed"
! grep -q "Topic: /stt_test/probe " "$WORK/remap.txt" || fail "--remap: /stt_test/probe still published"

# --start-offset and --duration: the window [0.5 s, 1.5 s) of the bag.
start_recorder "$WORK/window" --topics /stt_test/probe
replay "$WORK/replay_window.log" --rate 4 --start-offset 0.5 --duration 1.0
stop_recorder
probe_rows "$WORK/window" /stt_test/probe > "$WORK/window.txt"
python3 - "$WORK/window.txt" <<'PY' || fail "--start-offset 0.5 --duration 1.0: not the samples 50..149"
import sys
seqs = [int(l.split()[0]) for l in open(sys.argv[1])]
print(f"window: {len(seqs)} samples, seq {seqs[0] if seqs else None}..{seqs[-1] if seqs else None}")
assert seqs == list(range(50, 150))
PY

# --start-paused: nothing before the resume signal.
start_recorder "$WORK/paused" --topics /stt_test/probe
spawn "$WORK/replay_paused.log" "$STT_BIN_DIR/stt-replay" "$WORK/source" --domain "$domain" \
  --profile "$PROFILE" --wait-readers 20 --quiet --rate 4 --start-paused
paused=$SPAWNED_PID
wait_until 30 grep -q "paused; press Enter or send SIGUSR1" "$WORK/replay_paused.log" ||
  fail "--start-paused: the replayer did not say it paused"
sleep 1  # the window in which a replayer that ignored --start-paused would have published all
resumed_ns=$(date +%s%N)
kill -USR1 "$paused"
rc=0; wait_pid "$paused" 30 || rc=$?
cat "$WORK/replay_paused.log"
(( rc == 0 )) || fail "--start-paused: stt-replay exited with $rc after SIGUSR1"
stop_recorder
probe_rows "$WORK/paused" /stt_test/probe > "$WORK/paused.txt"
python3 - "$WORK/paused.txt" "$resumed_ns" "$count" <<'PY' || fail "--start-paused: published before the resume"
import sys
rows = [list(map(int, l.split())) for l in open(sys.argv[1])]
resumed = int(sys.argv[2])
early = [s for s, ts in rows if ts < resumed]
print(f"--start-paused: {len(rows)} samples, {len(early)} received before the resume")
assert not early and [s for s, _ in rows] == list(range(int(sys.argv[3])))
PY
echo "PASS stt-replay --rate, --loop, --remap, --start-offset, --duration, --start-paused"
