#!/usr/bin/env bash
# Flood test: the realtime 2-D run through launch.sh while a participant publishes garbage on
# rt/stt/plant_state as fast as it can (stt_flood_plant_state: bytes that do not deserialize and
# well-formed samples the adapter drops). The run must still meet the task with zero collisions
# and tube exits (lib.sh degraded_realtime_outcome_ok: the flood costs CPU), the controller must keep its rate (commands >= 80 %
# of rate x wall time: a displaced plant state leaves it without input, and it publishes nothing
# that cycle), count the garbage it received as dropped, and never apply it (the plant drops no
# malformed command or tube).
# The stack runs as a realtime stack is deployed, with launch.sh --rt-priority 20 (SCHED_FIFO, as
# realtime_run.sh); the flooder runs at normal priority, as a process that is not the stack's. On
# a lab network the flooding laptop has its own CPU; here it shares the stack's two cores, and at
# the stack's priority it took one of them (the controller kept 646 of its 1000 commands/s,
# docs/FUZZING.md). What the flood costs the stack itself, receiving, decoding and refusing every
# garbage sample, runs on the stack's own (SCHED_FIFO) threads and is what this test measures.
#   flood.sh DOMAIN FLOOD_BINARY [SCENARIO]
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
domain=${1:?domain id}
flood=${2:?stt_flood_plant_state binary}
scenario=${3:-$STT_SOURCE_DIR/tests/services/data/realtime_2d.yaml}
rate_hz=1000  # the plant's step rate (1 / sim.dt of realtime_2d.yaml): one command per state

partition=stt-flood-$$  # the run's partition, which the flooder joins
spawn "$WORK/launch.log" env STT_BIN_DIR="$STT_BIN_DIR" "$STT_SOURCE_DIR/deploy/launch.sh" \
  "$scenario" --realtime --rt-priority 20 --out "$WORK/rt" --domain "$domain" \
  --partition "$partition"
launch_pid=$SPAWNED_PID
spawn "$WORK/flood.log" "$flood" "$domain" "$PROFILE" 900 "$partition"
flood_pid=$SPAWNED_PID
rc=0; wait_pid "$launch_pid" 900 || rc=$?
kill -TERM "$flood_pid" 2>/dev/null; wait_pid "$flood_pid" 30
cat "$WORK/launch.log" "$WORK/flood.log"
(( rc == 124 )) && fail "realtime run under flood timed out"
grep -q '^flood: [1-9]' "$WORK/flood.log" || fail "the flooder published nothing"
degraded_realtime_outcome_ok "$rc" "$WORK/rt/summary.json" ||
  { tail -n 5 "$WORK"/rt/*.log >&2; fail "realtime run under flood exited $rc ($(exit_name "$rc"))"; }
line=$(grep -o 'published [0-9]* commands ([0-9]* with the stale brake), dropped [0-9]* messages' \
  "$WORK/rt/stt-controller.log" | tail -n 1)
[[ -n $line ]] || fail "no final count in the controller's log"
echo "controller: $line"
python3 - "$WORK/rt/summary.json" "$WORK/rt/stack_report.json" "$line" "$rate_hz" <<'PY' || exit 1
import json, re, sys
summary, report = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
published, brake, dropped = map(int, re.findall(r"\d+", sys.argv[3]))
rate, wall, steps = float(sys.argv[4]), summary["wall_time"], summary["steps"]
print(f"wall {wall:.1f} s, steps {steps}, commands {published} ({published / wall:.0f}/s), "
      f"dropped {dropped}, plant stale commands {report['stale_commands']}")
ok = True
if published < 0.8 * rate * wall:
    print(f"FAIL: the controller did not keep its rate ({published / wall:.0f}/s < 0.8 x {rate:.0f})")
    ok = False
if dropped < 100:
    print(f"FAIL: the controller counted {dropped} drops under the flood")
    ok = False
# Never applied: nothing derived from the garbage reached the plant (it dropped no command or
# tube as malformed). Stale cycles are reported, not judged: the flood costs the listener threads
# CPU, which on a loaded machine delays valid samples past --stale (the brake then acts, safely).
if report["dropped_messages"] != 0:
    print(f"FAIL: the plant dropped {report['dropped_messages']} malformed commands/tubes")
    ok = False
print(f"stale: controller brake cycles {brake} ({100.0 * brake / max(published, 1):.1f} %), "
      f"plant steps on stale commands {report['stale_commands']}")
sys.exit(0 if ok else 1)
PY
no_command_beyond_bound "$WORK/rt"
echo "PASS flood on rt/stt/plant_state"
