#!/usr/bin/env bash
# Killing the controller mid-run: the bridge's watchdog brakes the robot to a stop within its
# watchdog time plus its braking time (max(v / a_max, |omega| / alpha_max) at the moment), within
# its braking distance (the point's, measured by the bridge from odometry), and the run reports
# the fault (bridge log and run control).
#   diffdrive_watchdog.sh DOMAIN [SCENARIO]
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
domain=${1:?domain id}
scenario=${2:-$STT_SOURCE_DIR/deploy/scenarios/mobile_robot_2d_diffdrive.yaml}
out=$WORK/run
mkdir -p "$out"
args=(--scenario "$scenario" --profile "$PROFILE" --domain "$domain" --out "$out" --realtime)
declare -A pid
start() {
  spawn "$out/$1.console.log" "$STT_BIN_DIR/$1" "${args[@]}"
  pid[$1]=$SPAWNED_PID
}
names=(stt-world stt-obstacle-tracker stt-tube-generator stt-controller stt-diffdrive-sim stt-diffdrive-bridge)
for n in "${names[@]}"; do start "$n"; done
wait_ready "$out" 60 "${names[@]}"
sleep 6
kill -0 "${pid[stt-diffdrive-bridge]}" 2>/dev/null || fail "the run ended before the kill"
kill -KILL "${pid[stt-controller]}"
wait "${pid[stt-controller]}" 2>/dev/null
limit=$((SECONDS + 10))
until grep -q "watchdog: robot stopped" "$out/stt-diffdrive-bridge.log"; do
  (( SECONDS > limit )) && { tail -n 20 "$out/stt-diffdrive-bridge.log" >&2; fail "the robot did not stop within 10 s"; }
  sleep 0.1
done
grep -q "no valid command for" "$out/stt-diffdrive-bridge.log" || fail "the bridge did not report the fault"
python3 - "$out/stt-diffdrive-bridge.log" <<'PY' || fail "the stop exceeded the limits"
import re, sys
line = next(l for l in open(sys.argv[1]) if "watchdog: robot stopped" in l)
print(line.strip())
m = re.search(r"stopped ([\d.]+) s after .*?, ([\d.]+) m from .*watchdog ([\d.]+) s \+ brake ([\d.]+) s; braking distance ([\d.]+) m", line)
t, d, wd, tb, dist = map(float, m.groups())
# Margins: one odometry period (20 ms) and one bridge cycle (10 ms) of detection, the wheels'
# own lag behind the commanded twist (50 ms), and 5 mm of the point's rotation while stopping.
# The time is wall time, and the Bullet robot is a process on the same shared cores: with the
# suite running two tests at once it lagged its wall clock by more than 0.2 s once, so the time
# gets 0.5 s; the distance (the robot's own physics, load-independent) keeps its tight margin.
assert t <= wd + tb + 0.5, f"stop took {t} s > {wd} + {tb} + 0.5 s"
assert d <= dist + 0.005 + 0.05 * 0.5, f"travelled {d} m > braking distance {dist} m + margin"
PY
echo "PASS diffdrive watchdog"
