#!/usr/bin/env bash
# Realtime: killing the tube generator mid-run makes the controller command the bounded brake
# (|tau| <= tau_max) within its stale limit for the whole outage, the plant simulator reports the
# fault instead of hanging, and restarting the tube generator lets the run recover and reach the
# target with no tube exit, collision or input violation. The certificate's funnel may be exceeded
# only after the outage began: the brake stops the robot while the reference velocity v_r does
# not stop, so at the restart |e_v| is far outside rho_v (which has decayed to q_v) and Theorem 2's
# premise (e_v(0) inside the funnel) no longer holds; the monitor reports that honestly (exit
# EXIT_TASK_NOT_MET, unmet = the funnel alone, its worst sample after the kill).
#   kill_restart.sh DOMAIN [SCENARIO]
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
domain=${1:?domain id}
scenario=${2:-$STT_SOURCE_DIR/tests/services/data/realtime_2d.yaml}
out=$WORK/run
stale=0.05
mkdir -p "$out"
args=(--scenario "$scenario" --profile "$PROFILE" --domain "$domain" --out "$out" --realtime
      --stale "$stale")
declare -A pid
start() {
  spawn "$out/$1.console.log" "$STT_BIN_DIR/$1" "${args[@]}" --rt-priority "$(rt_priority_of "$1" 20)"
  pid[$1]=$SPAWNED_PID
}
for n in stt-world stt-obstacle-tracker stt-tube-generator stt-controller stt-plant-sim; do start "$n"; done
wait_ready "$out" 40 stt-world stt-obstacle-tracker stt-tube-generator stt-controller stt-plant-sim
at_mid_run 3.0
stale_reports=$(stale_tube_reports)
kill_stage stt-tube-generator
# The outage: until the controller braked on the stale tube and the plant ran 2 s of sim time on.
t_killed=$(sample_t "$domain" /stt/plant_state)
[[ -n $t_killed ]] || fail "no plant state after the kill"
wait_stale_tube "$stale_reports"
wait_until 60 sample_t_at_least "$domain" /stt/plant_state "$(awk -v t="$t_killed" 'BEGIN { print t + 2 }')" ||
  fail "the plant did not run 2 s on during the outage"
kill -0 "${pid[stt-plant-sim]}" 2>/dev/null || fail "plant simulator stopped during the outage"
restarted_at=$(date +%s.%N)
rm -f "$out/stt-tube-generator.ready"
start stt-tube-generator
wait_ready "$out" 60 stt-tube-generator  # the restarted one
rc=0; wait_pid "${pid[stt-plant-sim]}" 600 || rc=$?
(( rc == 124 )) && fail "the run did not end after the restart"
(( rc == EXIT_TASK_MET || rc == EXIT_TASK_NOT_MET )) || { tail -n 5 "$out"/*.log >&2; fail "plant simulator exited $rc ($(exit_name "$rc")), expected $EXIT_TASK_MET or $EXIT_TASK_NOT_MET"; }
grep -q "resuming a run in progress" "$out/stt-tube-generator.log" || fail "tube did not resume"
# Log lines start with "[YYYY-mm-dd HH:MM:SS.mmm]" (wall clock); the controller also reports stale
# input at its start (no tube yet), so only lines after the kill count.
python3 - "$out" "$killed_at" "$restarted_at" "$stale" "$rc" <<'PY' || fail "outage and recovery"
import datetime, json, re, sys
d, killed, restarted, stale = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
plant_exit_code = int(sys.argv[5])
def lines(name):
    for line in open(f"{d}/{name}.log"):
        yield datetime.datetime.strptime(line[1:24], "%Y-%m-%d %H:%M:%S.%f").timestamp(), line
def first(name, text, after):
    return next((ts for ts, line in lines(name) if text in line and ts >= after), None)
braked = first("stt-controller", "stale input", killed)
assert braked is not None, "controller did not report stale input after the kill"
print(f"controller braked {(braked - killed) * 1000:.1f} ms after the kill (stale limit {stale * 1000:.0f} ms)")
# Stale limit plus scheduling slack of a loaded 2-core machine.
assert braked - killed <= stale + 0.1, "brake too late"
assert first("stt-plant-sim", "FAULT tube stale", killed) is not None, "plant did not report the fault"
assert first("stt-controller", "inputs fresh again", restarted) is not None, "controller never resumed"
assert first("stt-plant-sim", "tube fresh again", restarted) is not None, "plant never saw a fresh tube"

s = json.load(open(d + "/summary.json")); r = json.load(open(d + "/stack_report.json"))
print("summary:", {k: s[k] for k in ("reached", "max_tau_ratio", "tube_exits", "collisions",
                                     "flagged_commands", "steps")})
print("stack report:", {k: r[k] for k in ("exit_code", "task_met", "faults", "fault_log",
                                          "stale_commands", "dropped_messages")})
# The outage in simulated time: from the plant's "tube stale" fault to its "tube fresh again".
fault = next(f for f in r["fault_log"] if "tube stale" in f)
t_stale = float(re.match(r"t = ([0-9.]+) s", fault).group(1))
t_fresh = min(float(m.group(1)) for _, line in lines("stt-plant-sim")
              for m in [re.search(r"tube fresh again at t = ([0-9.]+) s", line)] if m and
              float(m.group(1)) > t_stale)
outage_steps = (t_fresh - t_stale) / float(s["sim_time"] / (s["steps"] - 1))
# Every step of the outage applies a command flagged kControlStaleInput: the controller's bounded
# brake (or, without a fresh command, the plant's own; stale_commands counts only those). 80%
# leaves room for steps the loaded machine's scheduling shifts across the outage's ends.
print(f"outage t = {t_stale:.3f} .. {t_fresh:.3f} s: {outage_steps:.0f} steps, "
      f"{s['flagged_commands']} commands with the stale brake")
assert s["flagged_commands"] >= 0.8 * outage_steps, "the bounded brake did not act during the outage"
assert s["max_tau_ratio"] <= 1.0, "input bound violated"
assert s["reached"] and s["tube_exits"] == 0 and s["collisions"] == 0, "task not met"
if plant_exit_code != 0:
    funnel = s["certificate"]["funnel"]
    print(f"funnel after the restart: max |eps_v| {funnel['observed']:.3g} at t = {funnel['t']:.3f} s")
    assert s["unmet"] == ["certificate exceeded: funnel"], f"unmet beyond the funnel: {s['unmet']}"
    assert funnel["t"] >= t_stale, "funnel exceeded before the outage"
# The stack report carries the plant's verdict.
assert r["exit_code"] == plant_exit_code and r["task_met"] == (plant_exit_code == 0), "stack report"
assert r["outcome"] == s["outcome"], "stack report and summary disagree"
PY
no_command_beyond_bound "$out"
echo "PASS kill/restart (plant exit $rc)"
