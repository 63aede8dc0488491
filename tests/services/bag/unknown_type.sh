#!/usr/bin/env bash
# A topic type the recorder was not built with (stt_test/msg/Probe, defined only in this test's
# Probe.idl): recorded (its definition unknown to the recorder: encoding "unknown", empty text;
# with --definitions pointing at the test's IDL: ros2idl), then replayed into a subscriber of
# that type, which receives every sample with the published values.   unknown_type.sh DOMAIN
source "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
domain=${1:?domain id}
: "${STT_BAG_PROBE:?path of stt_bag_probe}"
count=200
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

record() {  # record BAG [EXTRA...]: one publisher run recorded into BAG
  local bag=$1; shift
  rm -f "$WORK/record.ready"
  spawn "$WORK/record.log" "$STT_BIN_DIR/stt-record" --out "$bag" --domain "$domain" \
    --profile "$PROFILE" --quiet --ready-file "$WORK/record.ready" --topics /stt_test/probe "$@"
  local recorder=$SPAWNED_PID
  for _ in $(seq 100); do [[ -f $WORK/record.ready ]] && break; sleep 0.05; done
  spawn "$WORK/pub.log" "$STT_BAG_PROBE" pub "$domain" "$count"
  local rc=0; wait_pid "$SPAWNED_PID" 60 || rc=$?
  (( rc == 0 )) || { cat "$WORK/pub.log"; fail "probe publisher exited with $rc"; }
  sleep 0.3
  kill -INT "$recorder"
  rc=0; wait_pid "$recorder" 20 || rc=$?
  (( rc == 0 )) || { cat "$WORK/record.log"; fail "stt-record exited with $rc"; }
}
record "$WORK/bag"
record "$WORK/bag_defined" --definitions "$here"
"$STT_BIN_DIR/stt-bag" info "$WORK/bag" | tee "$WORK/info.txt"
grep -q "Topic: /stt_test/probe | Type: stt_test/msg/Probe | Count: $count |" "$WORK/info.txt" ||
  fail "the probe topic is not recorded with all $count messages"
python3 - "$WORK/bag" "$WORK/bag_defined" <<'PY' || fail "stored definitions"
import glob, sqlite3, sys
def definition(bag):
    db = sqlite3.connect(glob.glob(f"{bag}/*.db3")[0])
    return db.execute("SELECT encoding, encoded_message_definition FROM message_definitions WHERE topic_type = 'stt_test/msg/Probe'").fetchone()
enc, text = definition(sys.argv[1])
assert (enc, text) == ("unknown", ""), (enc, text)
enc, text = definition(sys.argv[2])
assert enc == "ros2idl" and text.startswith("=" * 80 + "\nIDL: stt_test/msg/Probe\n") and "struct Probe" in text, (enc, text)
print("definitions: unknown without the IDL, ros2idl with --definitions")
PY

spawn "$WORK/sub.log" "$STT_BAG_PROBE" sub "$domain" "$count"
sub=$SPAWNED_PID
spawn "$WORK/replay.log" "$STT_BIN_DIR/stt-replay" "$WORK/bag" --domain "$domain" --profile "$PROFILE" \
  --wait-readers 20 --rate 4
rc=0; wait_pid "$SPAWNED_PID" 60 || rc=$?
cat "$WORK/replay.log"
(( rc == 0 )) || fail "stt-replay exited with $rc"
rc=0; wait_pid "$sub" 30 || rc=$?
(( rc == 0 )) || { tail -3 "$WORK/sub.log"; fail "the subscriber did not receive all $count samples"; }
python3 - "$WORK/sub.log" "$count" <<'PY' || fail "replayed values"
import sys
rows = [l.strip().split(",") for l in open(sys.argv[1]) if l.strip() and l[0].isdigit()]
assert len(rows) == int(sys.argv[2]), len(rows)
for i, (seq, value, note) in enumerate(rows):
    assert int(seq) == i and float(value) == i * 0.5 + 0.25 and note == f"probe {i}", rows[i]
print(f"replayed: {len(rows)} Probe samples equal to the published ones")
PY
echo "PASS unknown type recorded and replayed"
