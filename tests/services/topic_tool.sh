#!/usr/bin/env bash
# stt-topic on a live lockstep stack: `list -t` shows every rt/stt topic as /stt/... with its
# stt_msgs/msg/<Type>; `info` counts the plant state's publisher and subscriptions; `echo --once
# /stt/plant_state` prints a YAML sample whose x and v are finite numbers of the scenario's
# dimension; `hz` reports a rate > 0; an unknown topic is refused with a message and exit 1.
#   topic_tool.sh DOMAIN
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
domain=${1:?domain id}
topic=("$STT_BIN_DIR/stt-topic" --profile "$PROFILE" --domain "$domain")
# Long enough to stay up while the checks run; the EXIT trap reaps it.
sed -E 's/^(  duration:).*/\1 120.0/' "$STT_SOURCE_DIR/deploy/scenarios/mobile_robot_2d.yaml" \
  > "$WORK/long.yaml"
spawn "$WORK/launch.log" env STT_BIN_DIR="$STT_BIN_DIR" \
  "$STT_SOURCE_DIR/deploy/launch.sh" "$WORK/long.yaml" --out "$WORK/run" --domain "$domain"
for _ in $(seq 1 600); do
  grep -q "all processes matched" "$WORK/launch.log" 2>/dev/null && break
  sleep 0.1
done
grep -q "all processes matched" "$WORK/launch.log" || { cat "$WORK/launch.log" >&2; fail "stack never matched"; }

# Discovery is eventually consistent and this machine is loaded: a fresh participant may learn
# a busy process's endpoints only after a few announcement periods, hence the spin time and up
# to three tries (each a new stt-topic process).
expected=("/stt/plant_state [stt_msgs/msg/PlantState]"
          "/stt/obstacle_measurements [stt_msgs/msg/ObstacleMeasurements]"
          "/stt/obstacle_estimates [stt_msgs/msg/ObstacleEstimates]" "/stt/tube [stt_msgs/msg/Tube]"
          "/stt/command [stt_msgs/msg/Command]" "/stt/sim_events [stt_msgs/msg/SimEvent]"
          "/stt/health [stt_msgs/msg/Health]")
missing=("${expected[@]}")
for attempt in 1 2 3; do
  timeout 60 "${topic[@]}" list -t --spin-time 4 > "$WORK/list.txt" || fail "stt-topic list exited $?"
  missing=()
  for line in "${expected[@]}"; do grep -qxF "$line" "$WORK/list.txt" || missing+=("$line"); done
  (( ${#missing[@]} == 0 )) && break
  echo "list attempt $attempt lacks: ${missing[*]}"
done
cat "$WORK/list.txt"
(( ${#missing[@]} == 0 )) || fail "list -t lacks: ${missing[*]}"

timeout 60 "${topic[@]}" info /stt/plant_state --spin-time 4 > "$WORK/info.txt" || fail "stt-topic info exited $?"
cat "$WORK/info.txt"
grep -qxF "Type: stt_msgs/msg/PlantState" "$WORK/info.txt" || fail "info: wrong type"
grep -qxF "Publisher count: 1" "$WORK/info.txt" || fail "info: expected the plant as the one publisher"
subs=$(sed -n 's/^Subscription count: //p' "$WORK/info.txt")
(( subs >= 2 )) || fail "info: expected the tube generator and controller as subscriptions, got '$subs'"

timeout 60 "${topic[@]}" echo /stt/plant_state --once > "$WORK/echo.txt" || fail "stt-topic echo exited $?"
cat "$WORK/echo.txt"
python3 - "$WORK/echo.txt" <<'PY' || fail "echo --once: no finite x and v of length 2"
import math, sys
lines = open(sys.argv[1]).read().split("\n")
assert lines.count("---") == 1, "expected exactly one sample"
def seq(key):
    i = lines.index(key + ":")
    values = []
    for line in lines[i + 1:]:
        if not line.startswith("- "):
            break
        values.append(float(line[2:]))
    return values
for key in ("x", "v"):
    values = seq(key)
    assert len(values) == 2 and all(math.isfinite(v) for v in values), (key, values)
assert "  frame_id: world" in lines, "frame_id"
assert any(l.startswith("seq: ") for l in lines), "seq"
PY

timeout 60 "${topic[@]}" hz /stt/plant_state --duration 3 > "$WORK/hz.txt" || fail "stt-topic hz exited $?"
cat "$WORK/hz.txt"
rate=$(sed -n 's/^average rate: //p' "$WORK/hz.txt" | tail -1)
[[ -n $rate ]] || fail "hz printed no rate"
python3 -c "import sys; sys.exit(0 if float('$rate') > 0 else 1)" || fail "hz rate $rate is not > 0"
grep -qE $'^\tmin: [0-9.]+s max: [0-9.]+s std dev: [0-9.]+s window: [0-9]+$' "$WORK/hz.txt" \
  || fail "hz: no min/max/std dev/window line"

rc=0
timeout 60 "${topic[@]}" echo /stt/no_such_topic --once --timeout 2 > "$WORK/unknown.out" 2> "$WORK/unknown.err" || rc=$?
(( rc == 1 )) || fail "unknown topic: exit $rc, expected 1"
grep -qF "unknown topic '/stt/no_such_topic'" "$WORK/unknown.err" || { cat "$WORK/unknown.err" >&2; fail "unknown topic: no message"; }
echo "OK: stt-topic list/info/echo/hz on a live stack; unknown topic refused"
