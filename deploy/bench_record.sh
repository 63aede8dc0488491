#!/usr/bin/env bash
# Recorder throughput on the stack's own traffic, beside SQLite's bulk insert of the same rows.
#
# Usage: deploy/bench_record.sh [BUILD_DIR] [DURATION_S]     (run it inside the loopback guard)
#          BUILD_DIR   default <repo>/build (bin/stt-record and the four stack services)
#          DURATION_S  simulated = wall seconds of the realtime run, default 10
#   env STT_BENCH_DOMAIN  DDS domain (default 96); STT_BENCH_KEEP=DIR keeps the run and the bag
#       STT_BENCH_PAUSE_MS=P  stops the recorder (SIGSTOP) for P ms, 3 s after the stack is ready:
#                             a recorder not scheduled for P ms, as on a loaded host (default 0)
#       STT_RECORD_ARGS       passed to stt-record by launch.sh (e.g. a recorder option to compare)
#
# Method: deploy/scenarios/mobile_robot_2d.yaml copied with sim.duration = DURATION_S and run in
# realtime mode (plant at 1 kHz, controller at 1 kHz, every topic of the stack) by
#   deploy/launch.sh COPY --realtime --record BAG
# Recorder figures: messages and payload bytes in the bag over the span from its first to its
# last message (receive time), the recorder's largest queue depth, and loss: plant states in the
# bag: every plant step k (trace.csv rows) must have a recorded plant state with seq k, beside the
# recorder's own count (gaps in the writers' sequence numbers, all topics; docs/RECORDING.md,
# "Loss"). Baseline, same run, same machine: the bag's rows
# (topic_id, timestamp, data) inserted by Python's sqlite3 into a fresh database with the same
# schema and journal settings (WAL, synchronous=NORMAL) in one transaction, timed: SQLite's own
# bulk-insert ceiling. "headroom" = bulk rate / recorder's sustained rate. The machine is shared:
# absolute figures are noisy, the ratio within one run is what to compare.
source "$(dirname "${BASH_SOURCE[0]}")/lib/bench.sh"
bench_init "${1:-}"
duration="${2:-10}"
domain="${STT_BENCH_DOMAIN:-96}"
bench_require stt-record stt-world stt-plant-sim stt-controller stt-tube-generator stt-obstacle-tracker
work=$(mktemp -d /tmp/stt-bench-record.XXXXXX)
trap '[[ -n ${STT_BENCH_KEEP:-} ]] && cp -r "$work" "$STT_BENCH_KEEP"; rm -rf "$work"' EXIT
bench_scenario "${work}/scenario.yaml" "${duration}"
STT_BIN_DIR="${build}/bin" "${repo}/deploy/launch.sh" "${work}/scenario.yaml" --realtime \
  --domain "${domain}" --out "${work}/run" --record "${work}/bag" > "${work}/launch.log" 2>&1 &
launch=$!
pause_ms=${STT_BENCH_PAUSE_MS:-0}
if (( pause_ms > 0 )); then
  until [[ -f ${work}/run/stt-plant-sim.ready ]] || ! kill -0 "$launch" 2>/dev/null; do sleep 0.05; done
  sleep 3
  recorder=$(sed -nE 's/^stt-record pid ([0-9]+)$/\1/p' "${work}/run/stt-record.ready")
  kill -STOP "$recorder" && sleep "$(awk -v p="$pause_ms" 'BEGIN { print p / 1000 }')"
  kill -CONT "$recorder"
  echo "recorder (pid ${recorder}) stopped for ${pause_ms} ms"
fi
wait "$launch"
rc=$?
(( rc == 0 || rc == 3 )) || { cat "${work}/launch.log" >&2; echo "bench_record.sh: launch.sh exited with ${rc}" >&2; exit 1; }
tool="${build}/tests/services/bag/stt_bag_plant_states"
[[ -x $tool ]] || tool=""
python3 - "${work}/bag" "${work}/run" "${work}/bulk.db3" "${tool}" <<'PY'
import csv, glob, re, sqlite3, subprocess, sys, time
bag, run, bulk, tool = sys.argv[1:]
src = sqlite3.connect(glob.glob(f"{bag}/*.db3")[0])
rows = src.execute("SELECT topic_id, timestamp, data FROM messages ORDER BY id").fetchall()
n = len(rows)
size = sum(len(r[2]) for r in rows)
# The stepping window: first to last plant state (the recorder also sees the start-up).
state_id = src.execute("SELECT id FROM topics WHERE name = '/stt/plant_state'").fetchone()[0]
first, last = src.execute("SELECT MIN(timestamp), MAX(timestamp) FROM messages WHERE topic_id = ?", (state_id,)).fetchone()
window = [r for r in rows if first <= r[1] <= last]
span = (last - first) / 1e9
per_topic = src.execute("SELECT t.name, COUNT(m.id) FROM topics t JOIN messages m ON m.topic_id = t.id GROUP BY t.id ORDER BY t.name").fetchall()
states = dict(per_topic).get("/stt/plant_state", 0)
steps = sum(1 for _ in csv.reader(open(f"{run}/trace.csv"))) - 1
console = open(f"{run}/stt-record.console.log").read()
queue = re.search(r"max queue (\d+)", console)
seen_lost = re.search(r"(\d+) lost, max queue", console)
schema = ";".join(r[0] for r in src.execute("SELECT sql FROM sqlite_master WHERE sql IS NOT NULL"))
db = sqlite3.connect(bulk, isolation_level=None)
db.execute("PRAGMA journal_mode=WAL"); db.execute("PRAGMA synchronous=NORMAL")
db.executescript(schema)
t0 = time.perf_counter()
db.execute("BEGIN")
db.executemany("INSERT INTO messages(topic_id, timestamp, data) VALUES (?, ?, ?)", rows)
db.execute("COMMIT")
bulk_s = time.perf_counter() - t0
rec_rate, bulk_rate = len(window) / span, n / bulk_s
wsize = sum(len(r[2]) for r in window)
print(f"topics: " + ", ".join(f"{name} {c}" for name, c in per_topic))
print(f"recorder: {len(window)} messages, {wsize / 1e6:.2f} MB payload while the plant stepped ({span:.2f} s) = {rec_rate:.0f} msg/s, {wsize / 1e6 / span:.3f} MB/s; {n} messages in all; max queue {queue.group(1) if queue else '?'}")
seqs = None
if tool:
    out = subprocess.run([tool, bag], capture_output=True, text=True, check=True).stdout
    seqs = {int(l.split(",")[0]) for l in out.splitlines() if l}
if seqs is not None:
    missing = [k for k in range(steps) if k not in seqs]
    print(f"loss: {steps - len(missing)} of {steps} plant steps recorded ({len(missing)} missing); {states} plant state messages (the realtime plant repeats step 0 until the stack answers)")
else:
    print(f"loss: {states} plant state messages for {steps} plant steps (build stt_bag_plant_states for the per-step check)")
print(f"loss the recorder saw (gaps in the writers' sequence numbers, all topics): {seen_lost.group(1) if seen_lost else '?'}")
print(f"SQLite bulk insert (one transaction, WAL): {bulk_s * 1e3:.1f} ms = {bulk_rate:.0f} msg/s, {size / 1e6 / bulk_s:.1f} MB/s")
print(f"headroom (bulk rate / recorder's sustained rate): {bulk_rate / rec_rate:.0f}x")
PY
