#!/usr/bin/env bash
# The kill matrix (docs/FAULTS.md): SIGKILL of one process of a deploy/launch.sh run at a random
# step, and the outcome its row of the table states, checked:
#   lockstep, a stage killed:   launch.sh exits 4 (fault); summary.json says outcome "fault" and
#                               stack_report.json's fault_log names the missing answer;
#   realtime, a stage killed:   launch.sh restarts it (--restart-stages 1), the run goes on with
#                               the bounded brake during the outage (the tracker's too: the tube
#                               generator refuses stale estimates and publishes no tube) and
#                               meets the task;
#   the plant simulator killed: launch.sh exits 4, no summary.json, launch_fault.txt says why.
# Always: no wait without a timeout, no process of the run's process group left, no Fast DDS
# /dev/shm file of the run left unowned, trace.csv parses (complete rows only).
#   kill_matrix.sh DOMAIN lockstep|realtime tracker|tube|controller|plant
# The kill step comes from STT_KILL_SEED (default: random); the seed is printed, rerun with it.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
domain=${1:?domain id}
mode=${2:?lockstep or realtime}
victim=${3:?tracker, tube, controller or plant}
seed=${STT_KILL_SEED:-$(( $(date +%s%N) % 1000000 ))}
case $victim in
  tracker) name=stt-obstacle-tracker ;;
  tube) name=stt-tube-generator ;;
  controller) name=stt-controller ;;
  plant) name=stt-plant-sim ;;
  *) fail "unknown victim $victim" ;;
esac
RANDOM=$seed
out=$WORK/run
launch_args=(--out "$out" --domain "$domain")
if [[ $mode == lockstep ]]; then
  # lockstep_short lengthened to 6 s (6001 steps): room after the latest kill (step 2100) even
  # when a poll of trace.csv is slow on a loaded machine.
  sed -E 's/^(  duration:).*/\1 6.0/' "$STT_SOURCE_DIR/tests/services/data/lockstep_short.yaml" \
    > "$WORK/lockstep_6s.yaml"
  scenario=$WORK/lockstep_6s.yaml
  kill_step=$((100 + RANDOM % 2000))
  launch_args+=(--timeout 2)  # the plant's stage timeout: a fault 2 s after the kill
else
  scenario=$STT_SOURCE_DIR/tests/services/data/realtime_short.yaml  # ~11.5 s
  kill_step=$((1500 + RANDOM % 4000))  # 1.5 .. 5.5 s of the run (dt = 1 ms)
  launch_args+=(--realtime --restart-stages 1 --timeout 10)  # 10 s for the first tube
fi
echo "kill matrix: $mode, SIGKILL $name at step $kill_step (STT_KILL_SEED=$seed)"

# Its own process group (setsid), so that what is left of the run can be found by group.
spawn "$WORK/launch.log" setsid env STT_BIN_DIR="$STT_BIN_DIR" "$STT_SOURCE_DIR/deploy/launch.sh" \
  "$scenario" "${launch_args[@]}"
launcher=$SPAWNED_PID
limit=$((SECONDS + 60))
until grep -q "all processes matched" "$WORK/launch.log" 2>/dev/null; do
  kill -0 "$launcher" 2>/dev/null || { cat "$WORK/launch.log" >&2; fail "launch.sh ended before the stack matched"; }
  (( SECONDS < limit )) || fail "stack not matched within 60 s"
  sleep 0.1
done
group=$(ps -o pgid= -p "$launcher" | tr -d ' ')
read -r -a pids < <(sed -nE 's/.*\(pids ([0-9 ]+)\).*/\1/p' "$WORK/launch.log")
# launch.sh starts stt-world, the three stages, then the plant simulator, in that order.
declare -A pid_of=([stt-world]=${pids[0]} [stt-obstacle-tracker]=${pids[1]}
                   [stt-tube-generator]=${pids[2]} [stt-controller]=${pids[3]}
                   [stt-plant-sim]=${pids[4]})
# trace.csv reaches the disk in whole rows, 4 KiB at a time: step k is there up to ~20 steps
# after it ran. The kill lands at the first poll that sees at least kill_step rows.
rows() { local n; n=$(wc -l < "$out/trace.csv" 2>/dev/null) || n=1; echo $((n - 1)); }
limit=$((SECONDS + 60))
while (( $(rows) < kill_step )); do
  kill -0 "${pid_of[stt-plant-sim]}" 2>/dev/null || fail "the run ended before step $kill_step"
  (( SECONDS < limit )) || fail "step $kill_step not reached within 60 s"
  sleep 0.01
done
# The time is taken before the kill: on a loaded machine `date` may run tens of ms after it, later
# than the first reaction logged.
killed_at=$(date +%s.%N)
kill -KILL "${pid_of[$name]}" || fail "could not kill $name"
killed_step=$(rows)
echo "killed $name (pid ${pid_of[$name]}) with $killed_step steps in trace.csv"

rc=0; wait_pid "$launcher" 120 || rc=$?
cat "$WORK/launch.log"
(( rc == 124 )) && fail "launch.sh still running 120 s after the kill (a hang)"

# No process of the run is left (launch.sh and everything it started share the group).
sleep 0.2
left=$(ps -o pid=,cmd= -g "$group" || true)
[[ -z $left ]] || fail "processes of the run left after launch.sh exited: $left"
# No Fast DDS shared-memory file of the run's (now dead) processes is left behind.
leftovers=$(shm_unowned_files)
[[ -z $leftovers ]] || fail "shared-memory files left unowned: $leftovers"

python3 - "$out" "$mode" "$victim" "$rc" "$killed_at" <<'PY' || fail "outcome of the kill"
import csv, datetime, json, math, os, sys
out, mode, victim, rc, killed_at = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), float(sys.argv[5])

# trace.csv parses: a header, then complete rows of numbers, one per step, in time order.
text = open(f"{out}/trace.csv").read()
assert text.endswith("\n"), "trace.csv ends in a partial row"
rows = list(csv.reader(text.splitlines()))
header, body = rows[0], rows[1:]
assert header[0] == "t" and body, "trace.csv has no rows"
for i, row in enumerate(body):
    assert len(row) == len(header), f"trace.csv row {i + 1}: {len(row)} fields, header {len(header)}"
    [float(v) for v in row]
times = [float(r[0]) for r in body]
assert all(b > a for a, b in zip(times, times[1:])), "trace.csv times not increasing"
print(f"trace.csv: {len(body)} complete rows, t = {times[0]} .. {times[-1]} s")

# No stage logs an input age it cannot have (a sentinel such as 1e300 s before the first
# sample): every "age X s" of a stage's logs is a real age, within the run's wall time.
import glob, re
for path in glob.glob(f"{out}/stt-*.log"):
    for line in open(path):
        for m in re.finditer(r"age (-?[0-9][0-9.e+-]*) s", line):
            assert float(m.group(1)) < 1e3, f"{os.path.basename(path)}: impossible age: {line.strip()[:200]}"

def log_has(name, text):
    return any(text in line for line in open(f"{out}/{name}.log"))
def log_after(name, text, after):
    for line in open(f"{out}/{name}.log"):
        ts = datetime.datetime.strptime(line[1:24], "%Y-%m-%d %H:%M:%S.%f").timestamp()
        if ts >= after - 0.001 and text in line:  # log times are rounded to 1 ms
            return ts
    return None

if victim == "plant":
    assert rc == 4, f"launch.sh exited {rc}, expected 4 (fault: the plant simulator died)"
    assert not os.path.exists(f"{out}/summary.json"), "summary.json although the plant was killed"
    reason = open(f"{out}/launch_fault.txt").read()
    assert "stt-plant-sim died by signal 9" in reason, reason
    print("absent summary.json, reason:", reason.strip())
    sys.exit(0)

s = json.load(open(f"{out}/summary.json"))
r = json.load(open(f"{out}/stack_report.json"))
assert s["outcome"] == r["outcome"], "summary.json and stack_report.json disagree"
if mode == "lockstep":
    # A tube generator killed while it sends tube k may have reached the plant's reader and not
    # the controller's: the plant then holds tube k and times out on the controller's command k
    # (seen once in a fresh-clone run), so for it either stage may be named.
    expected = {"tracker": ["no tube"], "tube": ["no tube", "controller: no command"],
                "controller": ["controller: no command"]}[victim]
    assert rc == 4 and s["outcome"] == "fault" and r["exit_code"] == 4, \
        f"exit {rc}, outcome {s['outcome']}: expected 4 / fault"
    assert r["faults"] >= 1 and any("stage timeout" in f and any(e in f for e in expected)
                                    for f in r["fault_log"]), \
        f"fault_log does not name {expected}: {r['fault_log']}"
    assert log_has("stt-plant-sim", "FAULT stage timeout"), "plant log does not name the fault"
    print("named fault:", r["fault_log"])
    sys.exit(0)

# Realtime: the killed stage was restarted and the run met the task (or only missed the known
# realtime funnel bound), within the input bound, without tube exits or collisions.
launch = open(f"{os.path.dirname(out)}/launch.log").read()
assert "restarted" in launch, "launch.sh did not restart the stage"
ok = rc == 0 or (rc == 3 and s["unmet"] == ["certificate exceeded: funnel"])
assert ok and s["reached"] and s["tube_exits"] == 0 and s["collisions"] == 0, \
    f"exit {rc}: {s['unmet']}, tube exits {s['tube_exits']}, collisions {s['collisions']}"
assert s["max_tau_ratio"] <= 1.0, f"|tau|/tau_max = {s['max_tau_ratio']}"
if victim == "tube":
    assert log_after("stt-controller", "stale input", killed_at), "controller did not brake"
    assert log_after("stt-controller", "inputs fresh again", killed_at), "controller never resumed"
    assert any("tube stale" in f for f in r["fault_log"]), "plant did not report the stale tube"
    assert log_has("stt-tube-generator", "resuming a run in progress"), "tube did not resume"
    assert log_has("stt-tube-generator", "from the checkpoint of t ="), \
        "the restarted tube generator did not resume from its checkpoint"
elif victim == "controller":
    assert any("command stale" in f for f in r["fault_log"]), "plant did not report the stale command"
    assert r["stale_commands"] > 0, "the plant's bounded brake never acted"
    assert log_after("stt-plant-sim", "command fresh again", killed_at), "commands never resumed"
else:  # tracker: the tube generator refuses stale estimates: no tube, the controller brakes
    assert log_has("stt-obstacle-tracker", "matched"), "restarted tracker never matched"
    assert log_after("stt-tube-generator", "obstacle estimates", killed_at), \
        "the tube generator did not report the tracker's estimates stale"
    assert log_after("stt-tube-generator", "inputs fresh: tube published", killed_at), \
        "the tube generator never resumed"
    assert log_after("stt-controller", "stale input (tube", killed_at), \
        "the controller did not brake without a tube"
    assert log_after("stt-controller", "inputs fresh again", killed_at), "controller never resumed"
    assert any("tube stale" in f for f in r["fault_log"]), "plant did not report the stale tube"
    degraded = [h for h in r["health_log"]
                if h.startswith("stt-tube-generator degraded") and "obstacle estimates" in h]
    assert degraded, f"stack_report.json health_log does not name the estimates: {r['health_log']}"
    print("health_log:", degraded[0])
    # No tube was made from estimates older than the limit (the avoidance claim of every tube
    # rests on estimates within --estimates-age, grown by the speed bound).
    ages = [re.search(r"estimates age at use: max ([0-9.]+) s \(limit --estimates-age ([0-9.]+) s", l)
            for l in open(f"{out}/stt-tube-generator.log")]
    ages = [(float(m.group(1)), float(m.group(2))) for m in ages if m]
    assert ages, "the tube generator did not report the estimates' age at use"
    assert all(used <= limit for used, limit in ages), f"estimates used beyond the limit: {ages}"
    print(f"estimates age at use (max, limit) per tube generator run: {ages}")
print(f"realtime: exit {rc}, flagged commands {s['flagged_commands']}, stale commands "
      f"{r['stale_commands']}, faults {r['fault_log']}")
PY
echo "PASS kill matrix: $mode, $name killed with $killed_step steps in trace.csv (asked: step $kill_step, STT_KILL_SEED=$seed), launch.sh exit $rc"
