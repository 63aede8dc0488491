#!/usr/bin/env bash
# deploy/plot_run.py reads a ROS 2 bag folder: 2000 plant state, tube, command and obstacle
# measurement payloads of a lockstep run, captured live with `stt-topic echo --raw` and written
# into a rosbag2 sqlite3 bag, decode to the plant states of the run's trace.csv (x and v equal to
# 1e-12 at every captured step, at least 100 of them), its commands to the tau and e1 applied
# there (e1 <= 1: inside the tube), and plot_run.py draws the bag into a PNG.
#   plot_bag.sh DOMAIN
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
domain=${1:?domain id}
here=$(dirname "${BASH_SOURCE[0]}")
topic=("$STT_BIN_DIR/stt-topic" --profile "$PROFILE" --domain "$domain" --timeout 60)
# The stack starts first: with the loopback profile's initial peers (participant ids 0..3), tools
# started before it would take the ids the four stack processes need to find each other.
sed -E 's/^(  duration:).*/\1 120.0/' "$STT_SOURCE_DIR/deploy/scenarios/mobile_robot_2d.yaml" \
  > "$WORK/long.yaml"
spawn "$WORK/launch.log" env STT_BIN_DIR="$STT_BIN_DIR" "$STT_SOURCE_DIR/deploy/launch.sh" \
  "$WORK/long.yaml" --out "$WORK/run" --domain "$domain"
launcher=$SPAWNED_PID
wait_until 60 grep -q "all processes matched" "$WORK/launch.log" ||
  { cat "$WORK/launch.log" >&2; fail "stack never matched"; }
specs=()
captures=()
for entry in "plant_state PlantState" "tube Tube" "command Command" \
             "obstacle_measurements ObstacleMeasurements"; do
  read -r name type <<< "$entry"
  spawn "$WORK/$name.hex" "${topic[@]}" echo "/stt/$name" --raw -n 2000
  captures+=("$SPAWNED_PID")
  specs+=("/stt/$name=stt_msgs/msg/$type=$WORK/$name.hex")
done
for pid in "${captures[@]}"; do
  rc=0; wait_pid "$pid" 120 || rc=$?
  (( rc == 0 )) || fail "stt-topic echo --raw (pid $pid) exited $rc"
done
# SIGTERM stops the stack; the plant's trace.csv holds every step up to then.
kill -TERM "$launcher"
rc=0; wait_pid "$launcher" 60 || rc=$?
(( rc == 124 )) && fail "launch.sh still running 60 s after SIGTERM"
[[ -s $WORK/run/trace.csv ]] || { cat "$WORK/launch.log" >&2; fail "no trace.csv"; }

python3 "$here/write_bag.py" "$WORK/bag" "${specs[@]}" || fail "write_bag.py"
python3 - "$STT_SOURCE_DIR/deploy/lib" "$WORK/bag" "$WORK/run/trace.csv" <<'PY' || fail "bag does not decode to the run's trace"
import csv, sys
sys.path.insert(0, sys.argv[1])
import stt_bag
bag = stt_bag.read_bag(sys.argv[2])
rows = {}
with open(sys.argv[3]) as f:
    for r in csv.DictReader(f):
        rows[float(r["t"])] = r
states = bag["/stt/plant_state"]
compared = 0
for _, m in states:
    assert m["frame_id"] == "world" and m["source_id"] == "stt-plant-sim", m
    assert abs(m["stamp_ns"] - m["t"] * 1e9) <= 1.0, (m["stamp_ns"], m["t"])
    r = rows.get(m["t"])
    if r is None:
        continue
    for i, (x, v) in enumerate(zip(m["x"], m["v"])):
        assert abs(x - float(r["x%d" % i])) <= 1e-12, ("x", i, m["t"], x, r["x%d" % i])
        assert abs(v - float(r["v%d" % i])) <= 1e-12, ("v", i, m["t"], v, r["v%d" % i])
    compared += 1
tubes = {m["seq"]: m for _, m in bag["/stt/tube"]}
commands = {m["seq"]: m for _, m in bag["/stt/command"]}
for k, m in tubes.items():
    assert m["radius"] > 0 and len(m["center"]) == 2, m
# Each command is the one the plant applied at its state's time (trace.csv's tau and e1), and the
# robot stayed inside the tube (e1 <= 1: the lockstep run has no tube exit).
commands_compared = 0
for k, m in commands.items():
    assert len(m["tau"]) == 2 and m["frame_id"] == "world", m
    assert 0 <= m["e1"] <= 1, ("e1 outside [0, 1]", m["t"], m["e1"])
    r = rows.get(m["t"])
    if r is None:
        continue
    for i, tau in enumerate(m["tau"]):
        assert abs(tau - float(r["tau%d" % i])) <= 1e-12, ("tau", i, m["t"], tau, r["tau%d" % i])
    assert abs(m["e1"] - float(r["e1"])) <= 1e-12, ("e1", m["t"], m["e1"], r["e1"])
    commands_compared += 1
print("compared %d plant states and %d commands with trace.csv; %d tubes, %d commands, "
      "%d measurement batches" % (compared, commands_compared, len(tubes), len(commands),
                                  len(bag["/stt/obstacle_measurements"])))
assert compared >= 100 and commands_compared >= 100, (compared, commands_compared)
PY
/usr/bin/python3 "$STT_SOURCE_DIR/deploy/plot_run.py" "$WORK/bag" --scenario "$WORK/long.yaml" \
  --out "$WORK/bag.png" \
  > "$WORK/plot.log" 2>&1 || { cat "$WORK/plot.log" >&2; fail "plot_run.py on the bag"; }
size=$(stat -c %s "$WORK/bag.png" 2>/dev/null || echo 0)
(( size > 10000 )) || fail "bag plot $WORK/bag.png is $size bytes"
echo "OK: a bag of a lockstep run decodes to its trace and plots ($size bytes)"
