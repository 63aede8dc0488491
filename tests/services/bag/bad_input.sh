#!/usr/bin/env bash
# Every bad input of stt-record, stt-bag and stt-replay gives its message and exit code, never a
# crash: 2 for a bad command line / profile / output folder, 5 for a bag that cannot be read
# (missing, not SQLite, wrong schema, truncated, damaged QoS text, not a lockstep recording).
#   bad_input.sh DOMAIN
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
domain=${1:?domain id}
failures=0

# expect CODE PATTERN CMD...: CMD exits with CODE and its output matches PATTERN (grep -E).
expect() {
  local code=$1 pattern=$2; shift 2
  local rc=0
  timeout 60 "$@" > "$WORK/out.txt" 2>&1 || rc=$?
  if (( rc != code )) || ! grep -Eq -e "$pattern" "$WORK/out.txt"; then
    echo "FAIL: $* -> exit $rc (want $code), output:" >&2; sed 's/^/    /' "$WORK/out.txt" >&2
    failures=$((failures + 1))
  else
    echo "ok: exit $rc: $(grep -Em1 -e "$pattern" "$WORK/out.txt")"
  fi
}

# Bags made here with Python's sqlite3: a good one (rosbag2 schema, 20000 messages), one with
# the wrong schema, a truncated copy, a text file, a bag whose QoS text is not YAML, one with a
# text timestamp.
python3 - "$WORK" <<'PY'
import os, sqlite3, sys
w = sys.argv[1]
qos = "- history: 3\n  depth: 0\n  reliability: 1\n  durability: 2\n  liveliness: 1\n  avoid_ros_namespace_conventions: false"
def make(folder, qos_text=qos, n=20000):
    os.makedirs(folder)
    db = sqlite3.connect(f"{folder}/{os.path.basename(folder)}_0.db3")
    db.executescript("""
      CREATE TABLE schema(schema_version INTEGER PRIMARY KEY,ros_distro TEXT NOT NULL);
      CREATE TABLE metadata(id INTEGER PRIMARY KEY,metadata_version INTEGER NOT NULL,metadata TEXT NOT NULL);
      CREATE TABLE topics(id INTEGER PRIMARY KEY,name TEXT NOT NULL,type TEXT NOT NULL,serialization_format TEXT NOT NULL,offered_qos_profiles TEXT NOT NULL,type_description_hash TEXT NOT NULL);
      CREATE TABLE message_definitions(id INTEGER PRIMARY KEY,topic_type TEXT NOT NULL,encoding TEXT NOT NULL,encoded_message_definition TEXT NOT NULL,type_description_hash TEXT NOT NULL);
      CREATE TABLE messages(id INTEGER PRIMARY KEY,topic_id INTEGER NOT NULL,timestamp INTEGER NOT NULL,data BLOB NOT NULL);
      CREATE INDEX timestamp_idx ON messages (timestamp ASC);
      INSERT INTO schema VALUES (4, 'test');""")
    db.execute("INSERT INTO topics VALUES (1, '/other/blob', 'other_msgs/msg/Blob', 'cdr', ?, '')", (qos_text,))
    db.executemany("INSERT INTO messages(topic_id, timestamp, data) VALUES (1, ?, ?)",
                   ((1_000_000_000 + i * 1000, bytes([0, 1, 0, 0]) + os.urandom(60)) for i in range(n)))
    db.commit()
    db.close()
make(f"{w}/good")
make(f"{w}/badqos", qos_text="- history: [unclosed", n=10)
make(f"{w}/texttime", n=10)  # one timestamp stored as text: SQLite keeps any type in a column
db = sqlite3.connect(f"{w}/texttime/texttime_0.db3")
db.execute("UPDATE messages SET timestamp = 'soon' WHERE id = 4")
db.commit(); db.close()
os.makedirs(f"{w}/wrong")
db = sqlite3.connect(f"{w}/wrong/wrong_0.db3")
db.execute("CREATE TABLE readings(id INTEGER PRIMARY KEY, value REAL)")
db.commit(); db.close()
os.makedirs(f"{w}/truncated")
data = open(f"{w}/good/good_0.db3", "rb").read()
open(f"{w}/truncated/truncated_0.db3", "wb").write(data[: len(data) // 2])
os.makedirs(f"{w}/text")
open(f"{w}/text/text_0.db3", "w").write("this is not a database\n" * 10)
os.makedirs(f"{w}/empty_folder")
PY

for tool in "stt-bag info" "stt-replay"; do
  read -ra cmd <<< "$tool"
  cmd[0]=$STT_BIN_DIR/${cmd[0]}
  expect 5 "does not exist" "${cmd[@]}" "$WORK/missing"
  expect 5 "no \.db3 file" "${cmd[@]}" "$WORK/empty_folder"
  expect 5 "is not an SQLite database" "${cmd[@]}" "$WORK/text"
  expect 5 "no rosbag2 (messages|topics) table \(wrong schema\)" "${cmd[@]}" "$WORK/wrong"
  expect 5 "is damaged \(truncated or corrupted\)" "${cmd[@]}" "$WORK/truncated"
  expect 5 "offered_qos_profiles" "${cmd[@]}" "$WORK/badqos"
  expect 5 "1 message\\(s\\) with a topic_id or timestamp that is not an integer.*message id 4.*'soon' of type text" "${cmd[@]}" "$WORK/texttime"
done
expect 0 "Count: 20000" "$STT_BIN_DIR/stt-bag" info "$WORK/good"
expect 2 "" "$STT_BIN_DIR/stt-bag"
expect 2 "" "$STT_BIN_DIR/stt-bag" info
replay=("$STT_BIN_DIR/stt-replay" --domain "$domain" --profile "$PROFILE")
expect 2 "--rate" "${replay[@]}" "$WORK/good" --rate 0
expect 2 "is not FROM:=TO" "${replay[@]}" "$WORK/good" --remap /a/b
expect 2 "the bag has no topic /stt/nothing" "${replay[@]}" "$WORK/good" --topics /stt/nothing
expect 2 "takes none of" "${replay[@]}" "$WORK/good" --lockstep --rate 2
expect 2 "profile file '$WORK/none.xml' does not exist" "$STT_BIN_DIR/stt-replay" "$WORK/good" --profile "$WORK/none.xml"
expect 5 "not a recording of a lockstep run" "${replay[@]}" "$WORK/good" --lockstep
record=("$STT_BIN_DIR/stt-record" --domain "$domain" --profile "$PROFILE" --duration 0.1 --quiet)
expect 2 "exists and is not an empty folder" "${record[@]}" --out "$WORK/good"
expect 2 "invalid regular expression" "${record[@]}" --out "$WORK/r1" --exclude "(["
expect 2 "profile file '$WORK/none.xml' does not exist" "$STT_BIN_DIR/stt-record" --out "$WORK/r2" --profile "$WORK/none.xml"
expect 2 "--batch" "${record[@]}" --out "$WORK/r3" --batch 0
expect 0 "0 messages on 0 topics, 0 bytes of payload, 0 lost" "${record[@]}" --out "$WORK/r4"
expect 0 "Messages:          0" "$STT_BIN_DIR/stt-bag" info "$WORK/r4"

# The participant options are the services' own (stt::dds::AddParticipantOptions and
# PrepareParticipant): the same names, ranges and checks in all three tools.
topic=("$STT_BIN_DIR/stt-topic" --profile "$PROFILE")
expect 2 "security files rejected: .*$WORK/nokeys" "${record[@]}" --out "$WORK/r5" --secure "$WORK/nokeys"
[[ ! -e $WORK/r5 ]] || { echo "FAIL: stt-record made its bag before the security check" >&2; failures=$((failures + 1)); }
expect 2 "security files rejected: .*$WORK/nokeys" "${replay[@]}" "$WORK/good" --secure "$WORK/nokeys"
expect 2 "security files rejected: .*$WORK/nokeys" "${topic[@]}" --domain "$domain" --secure "$WORK/nokeys" list
expect 2 "wildcard character" "${record[@]}" --out "$WORK/r6" --partition "run*"
expect 2 "wildcard character" "${replay[@]}" "$WORK/good" --partition "*"
expect 2 "wildcard character" "${topic[@]}" --domain "$domain" --partition "r?n" list
for tool in stt-record stt-replay stt-topic; do
  expect 2 "--domain" "$STT_BIN_DIR/$tool" --domain 233 $([[ $tool == stt-replay ]] && echo "$WORK/good") $([[ $tool == stt-topic ]] && echo list)
done
# "*" (every partition) is a reading tool's default: stt-topic and stt-record take it.
expect 0 "0 messages on 0 topics" "${record[@]}" --out "$WORK/r7" --partition "*"

(( failures == 0 )) || fail "$failures bad-input checks failed"
echo "PASS bad inputs"
