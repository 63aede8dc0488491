#!/usr/bin/env bash
# A reader nobody here wrote: Foxglove's rosbag2 reader and CDR deserializer (npm packages,
# installed by deploy/run-tests.sh with `npm ci` in tests/services/bag_reader) open a recorded
# lockstep run and decode every message from the ros2idl definitions stored in the bag; the
# decoded plant states equal trace.csv.   foxglove_reader.sh DOMAIN READER_DIR
# Exit 77 (skipped) only when node is not installed.
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
domain=${1:?domain id}
reader_dir=${2:?folder of read_bag.js}
if ! command -v node > /dev/null; then
  echo "SKIP: node is not installed (Debian package nodejs); the Foxglove reader test needs it"
  exit 77
fi
[[ -d $reader_dir/node_modules/@foxglove/rosbag2-web ]] ||
  fail "$reader_dir/node_modules is missing: run 'npm ci' there (deploy/run-tests.sh does)"

spawn "$WORK/launch.log" env STT_BIN_DIR="$STT_BIN_DIR" "$STT_SOURCE_DIR/deploy/launch.sh" \
  "$STT_SOURCE_DIR/tests/services/data/lockstep_short.yaml" --out "$WORK/run" --domain "$domain" \
  --record "$WORK/bag"
rc=0; wait_pid "$SPAWNED_PID" 300 || rc=$?
(( rc == EXIT_TASK_MET || rc == EXIT_TASK_NOT_MET )) || { cat "$WORK/launch.log"; fail "launch.sh exited with $rc"; }

node "$reader_dir/read_bag.js" "$WORK/bag" "$WORK/states.csv" > "$WORK/node.log" 2>&1 ||
  { cat "$WORK/node.log"; fail "the Foxglove reader could not decode the bag"; }
cat "$WORK/node.log"
python3 - "$WORK/bag" "$WORK/node.log" "$WORK/states.csv" "$WORK/run/trace.csv" <<'PY' || fail "decoded messages"
import csv, re, sqlite3, sys
bag, log, states_csv, trace = sys.argv[1:]
db = sqlite3.connect(f"{bag}/bag_0.db3")
counts = dict(db.execute("SELECT t.name, COUNT(m.id) FROM topics t JOIN messages m ON m.topic_id = t.id GROUP BY t.id"))
decoded = dict((m[0], int(m[1])) for m in re.findall(r"^(\S+): (\d+) messages decoded$", open(log).read(), re.M))
assert decoded == counts, f"decoded {decoded}, stored {counts}"
rows = list(csv.DictReader(open(trace)))
states = [r for r in csv.reader(open(states_csv)) if r]
assert len(states) == len(rows), f"{len(states)} states, {len(rows)} trace rows"
n = sum(1 for k in rows[0] if k.startswith("x"))
for k, (s, r) in enumerate(zip(states, rows)):
    want = [float(r["t"])] + [float(r[f"x{i}"]) for i in range(n)] + [float(r[f"v{i}"]) for i in range(n)]
    assert int(s[0]) == k and list(map(float, s[1:])) == want, f"step {k}: {s} != {want}"
print(f"Foxglove reader: {sum(decoded.values())} messages on {len(decoded)} topics decoded, {len(states)} plant states equal to trace.csv")
PY
echo "PASS Foxglove reader"
