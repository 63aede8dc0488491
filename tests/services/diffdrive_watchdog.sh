#!/usr/bin/env bash
# Killing the controller mid-run: the bridge's watchdog begins braking within its watchdog time,
# the robot stops within its braking distance (the point's, measured by the bridge from odometry;
# the brake takes max(v / a_max, |omega| / alpha_max)), and the run reports the fault (bridge log
# and run control).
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
# Mid-run: the robot driving for 3 s of its own time (the bridge's plant state).
wait_until 60 sample_t_at_least "$domain" /stt/plant_state 3.0 || fail "the run did not reach t = 3 s"
kill -0 "${pid[stt-diffdrive-bridge]}" 2>/dev/null || fail "the run ended before the kill"
killed_at=$(date +%s.%N)
kill -KILL "${pid[stt-controller]}"
wait "${pid[stt-controller]}" 2>/dev/null
limit=$((SECONDS + 10))
until grep -q "watchdog: robot stopped" "$out/stt-diffdrive-bridge.log"; do
  (( SECONDS > limit )) && { tail -n 20 "$out/stt-diffdrive-bridge.log" >&2; fail "the robot did not stop within 10 s"; }
  sleep 0.1
done
grep -q "no valid command for" "$out/stt-diffdrive-bridge.log" || fail "the bridge did not report the fault"
python3 - "$out/stt-diffdrive-bridge.log" "$killed_at" <<'PY' || fail "the stop exceeded the limits"
import datetime, re, sys
log, killed_at = sys.argv[1], float(sys.argv[2])
def stamp(line):
    return datetime.datetime.strptime(line[1:24], "%Y-%m-%d %H:%M:%S.%f").timestamp()
line = next(l for l in open(log) if "watchdog: robot stopped" in l)
print(line.strip())
m = re.search(r"stopped ([\d.]+) s after .*?, ([\d.]+) m from .*watchdog ([\d.]+) s \+ brake ([\d.]+) s; braking distance ([\d.]+) m", line)
t, d, wd, tb, dist = map(float, m.groups())
# The brake begins within the watchdog time of the kill (wall time; margin 0.3 s: one bridge
# cycle, 10 ms, plus scheduling of the bridge on 2 cores shared with the suite; a watchdog that
# does not fire, or fires more than 0.3 s late, fails it), and the robot travels at most its
# braking distance (margins: one odometry period (20 ms) of detection at the brake's speed, the
# wheels' own lag behind the commanded twist, and 5 mm of the point's rotation while stopping).
# When the robot comes to rest below the bridge's thresholds (1 mm/s, 0.01 rad/s) is printed, not
# bounded beyond the 10 s above: in one fresh-clone run the Bullet robot had covered its braking
# distance (0.0109 m of 0.0104 m) but read above the thresholds for 2 s more, while the suite ran
# two tests on 2 cores.
brake = next(stamp(l) for l in open(log) if "no valid command for" in l and stamp(l) >= killed_at - 0.001)
print(f"brake began {brake - killed_at:.3f} s after the kill (watchdog {wd} s); at rest {t:.3f} s "
      f"after the last valid command (watchdog + brake time {wd + tb:.3f} s)")
assert brake - killed_at <= wd + 0.3, f"brake began {brake - killed_at:.3f} s after the kill > {wd} + 0.3 s"
assert d <= dist + 0.005 + 0.05 * 0.5, f"travelled {d} m > braking distance {dist} m + margin"
PY
echo "PASS diffdrive watchdog"
