#!/usr/bin/env bash
# A lockstep run recorded with deploy/launch.sh --record, then replayed as the plant.
#   record_replay.sh DOMAIN SCENARIO DURATION_S
# 1. every per-step topic has exactly one message per step (trace.csv rows), the run's two sim
#    events are there, and stt-bag info reports the same counts;
# 2. every recorded plant state decodes (generated types) to the numbers of trace.csv;
# 3. stt-replay --lockstep into fresh tracker, tube generator and controller processes: their
#    commands and tubes equal the recorded ones at every step (exit 0);
# 4. the same replay of the bag with two recorded commands edited: exit 3, naming the first.
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
domain=${1:?domain id}
scenario=${2:?scenario}
sed -E "s/^(  duration:).*/\1 ${3:?duration}/" "$scenario" > "$WORK/scenario.yaml"
scenario=$WORK/scenario.yaml
: "${STT_BAG_PLANT_STATES:?path of stt_bag_plant_states}"

spawn "$WORK/launch.log" env STT_BIN_DIR="$STT_BIN_DIR" "$STT_SOURCE_DIR/deploy/launch.sh" \
  "$scenario" --out "$WORK/run" --domain "$domain" --record "$WORK/bag"
rc=0; wait_pid "$SPAWNED_PID" 300 || rc=$?
cat "$WORK/launch.log"
(( rc == EXIT_TASK_MET || rc == EXIT_TASK_NOT_MET )) || fail "launch.sh exited with $rc ($(exit_name "$rc"))"
[[ -f $WORK/bag/metadata.yaml && -f $WORK/bag/bag_0.db3 ]] || fail "no bag folder from --record"

steps=$(( $(wc -l < "$WORK/run/trace.csv") - 1 ))
"$STT_BIN_DIR/stt-bag" info "$WORK/bag" > "$WORK/info.txt" || fail "stt-bag info failed"
cat "$WORK/info.txt"
python3 - "$WORK/bag" "$steps" "$WORK/info.txt" <<'PY' || fail "recorded counts"
import re, sqlite3, sys
bag, steps, info = sys.argv[1], int(sys.argv[2]), open(sys.argv[3]).read()
db = sqlite3.connect(f"{bag}/bag_0.db3")
counts = dict(db.execute("SELECT t.name, COUNT(m.id) FROM topics t LEFT JOIN messages m ON m.topic_id = t.id GROUP BY t.id"))
for t in ["/stt/plant_state", "/stt/obstacle_measurements", "/stt/obstacle_estimates", "/stt/tube", "/stt/command"]:
    assert counts.get(t) == steps, f"{t}: {counts.get(t)} messages, {steps} steps"
    assert re.search(rf"Topic: {t} \| Type: \S+ \| Count: {steps} \|", info), f"stt-bag info: {t}"
assert counts.get("/stt/run_control") == 2, f"run_control: {counts.get('/stt/run_control')} (run started, finished; the plant contract's run control since issue 9)"
assert f"Messages:          {sum(counts.values())}" in info, "stt-bag info: total"
types = dict(db.execute("SELECT name, type FROM topics"))
assert types["/stt/plant_state"] == "stt_msgs/msg/PlantState", types
defs = {t: (e, d) for t, e, d in db.execute("SELECT topic_type, encoding, encoded_message_definition FROM message_definitions")}
for t in set(types.values()):
    enc, text = defs[t]
    assert enc == "ros2idl" and text.startswith("=" * 80 + "\nIDL: " + t + "\n"), f"definition of {t}"
    # Every stack type includes its header's IDL: two sections at least.
    assert text.count("=" * 80 + "\nIDL: ") >= 2, f"definition of {t} without its includes"
print(f"counts: {steps} per step topic, definitions of {len(defs)} types")
PY

"$STT_BAG_PLANT_STATES" "$WORK/bag" > "$WORK/states.csv" || fail "plant states do not decode"
python3 - "$WORK/states.csv" "$WORK/run/trace.csv" <<'PY' || fail "recorded plant states differ from trace.csv"
import csv, sys
states = [list(map(float, r)) for r in csv.reader(open(sys.argv[1]))]
rows = list(csv.DictReader(open(sys.argv[2])))
assert len(states) == len(rows), f"{len(states)} states, {len(rows)} trace rows"
n = sum(1 for k in rows[0] if k.startswith("x"))
for k, (s, r) in enumerate(zip(states, rows)):
    assert int(s[0]) == k, f"state {k} has seq {s[0]}"
    want = [float(r["t"])] + [float(r[f"x{i}"]) for i in range(n)] + [float(r[f"v{i}"]) for i in range(n)]
    assert len(s) - 1 == len(want), f"step {k}: {len(s) - 1} numbers, trace has {len(want)}"
    for a, b in zip(s[1:], want):
        assert a == b, f"step {k}: bag {s[1:]} != trace {want}"
print(f"plant states: {len(states)} equal to trace.csv")
PY

# Replay as the plant into fresh stages: replay BAG NAME, the exit code in $rc, output NAME.log.
replay() {
  local bag=$1 name=$2 n
  mkdir -p "$WORK/$name"
  for n in stt-obstacle-tracker stt-tube-generator stt-controller; do
    spawn "$WORK/$name/$n.console.log" "$STT_BIN_DIR/$n" --scenario "$scenario" --profile "$PROFILE" \
      --domain "$domain" --out "$WORK/$name"
  done
  spawn "$WORK/$name.log" "$STT_BIN_DIR/stt-replay" "$bag" --lockstep --domain "$domain" \
    --profile "$PROFILE"
  rc=0; wait_pid "$SPAWNED_PID" 300 || rc=$?
  cat "$WORK/$name.log"
}
replay "$WORK/bag" replay
(( rc == 0 )) || fail "stt-replay --lockstep exited with $rc"
grep -q "EQUAL to the recording at every step" "$WORK/replay.log" || fail "no equality verdict"
grep -q "^stt-replay: --lockstep: $steps steps replayed of $steps recorded" "$WORK/replay.log" ||
  fail "not every step replayed"

# 4. The same bag with the recorded command of two steps edited (tau_0 + 1e-6, above the 1e-9
#    tolerance): the replay reports the first of them and exits 3.
cp -r "$WORK/bag" "$WORK/bag_edited"
first=$((steps / 2)) second=$((steps / 2 + 7))
python3 - "$WORK/bag_edited" "$STT_SOURCE_DIR/deploy/lib" "$first" "$second" <<'PY' || fail "editing the bag"
import glob, sqlite3, struct, sys
sys.path.insert(0, sys.argv[2])
import stt_bag
db = sqlite3.connect(glob.glob(f"{sys.argv[1]}/*.db3")[0])
wanted, edited = {int(sys.argv[3]), int(sys.argv[4])}, 0
for mid, data in db.execute("SELECT m.id, m.data FROM messages m JOIN topics t ON t.id = m.topic_id "
                            "WHERE t.name = '/stt/command'").fetchall():
    c = stt_bag.Cdr(data)
    if stt_bag._header(c)["seq"] not in wanted:
        continue
    c.float64()  # t
    assert c.uint32() > 0, "a command without tau"
    c.pos += (-c.pos) % 8
    at = 4 + c.pos  # tau_0, after the encapsulation header
    (tau0,) = struct.unpack_from(c.endian + "d", data, at)
    data = bytearray(data)
    struct.pack_into(c.endian + "d", data, at, tau0 + 1e-6)
    db.execute("UPDATE messages SET data = ? WHERE id = ?", (bytes(data), mid))
    edited += 1
db.commit()
assert edited == 2, f"{edited} commands edited"
print(f"edited the recorded tau_0 of steps {sorted(wanted)}")
PY
replay "$WORK/bag_edited" replay_edited
(( rc == 3 )) || fail "stt-replay --lockstep of an edited bag exited with $rc, expected 3 (outputs differ)"
grep -q "^stt-replay: --lockstep: DIFFERENT from the recording, first at step $first (command.tau)$" \
  "$WORK/replay_edited.log" || fail "the replay does not name step $first (command.tau) as the first difference"
echo "PASS record and replay-as-plant"
