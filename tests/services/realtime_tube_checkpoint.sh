#!/usr/bin/env bash
# Realtime: a tube generator killed (SIGKILL) at about 3 s and restarted at once resumes from its
# persisted checkpoint (rt/stt/tube_checkpoint, services/stages/tube_generator/checkpoint.hpp), not from
# the robot's position:
#  - its log says "resuming a run in progress at t = T s from the checkpoint of t = T_ck s";
#  - the checkpoint is a tube published before the kill (trace.csv has a centre within v_c --stale
#    of it in the --stale after its time) and at most
#    one checkpoint period (+ slack) older than the last tube before the kill;
#  - the first tube after the restart continues the last one before it: |c_first - c_last| <=
#    v_c (t_first - t_last) + 1 mm, v_c = max(k1, hypot(k2, k3)) the bound of |dc/dt| (eqn:cen_dyn:
#    dc/dt = lambda k1 gamma + (1 - lambda)(k2 m + k3 m_perp), |gamma| < 1, m and m_perp orthonormal,
#    lambda in [0, 1]); for tests/services/data/realtime_2d.yaml v_c = 0.06 m/s, so about 0.1 m for
#    a 1.5 s outage, a quarter of r_max = 0.45 m;
#  - and it is the checkpoint advanced by the tube law (the restart's log line), not a tube
#    centred on the robot's x: |c_first - c_adv| <= v_c (t_first - t_resume) + 1e-5 m. A
#    centre-on-x resume fails here (tried: 0.072 m off, bound 0.032 m) though it passes the
#    continuity bound above;
#  - the plant takes the new writer's tube at once: t_first - t_resume <= --stale + 0.2 s (its
#    tube reader follows another writer once the one it followed has been silent for --stale, the
#    writer silence of a realtime service; with the lockstep's 1 s the gap was about 0.7 s);
#  - the run meets its task as kill_restart.sh's does (reached, no tube exit, no collision,
#    |tau| <= tau_max; the funnel may be exceeded after the outage, same reason).
# STT_CHECKPOINT_SECURE=1: the same with DDS-Security (keys made here by make-keys.sh: the tube
# generator's permissions grant it rt/stt/tube_checkpoint both ways).
#   realtime_tube_checkpoint.sh DOMAIN [SCENARIO]
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
domain=${1:?domain id}
scenario=${2:-$STT_SOURCE_DIR/tests/services/data/realtime_2d.yaml}
out=$WORK/run
stale=0.05
period=0.1
mkdir -p "$out"
args=(--scenario "$scenario" --profile "$PROFILE" --domain "$domain" --out "$out" --realtime
      --stale "$stale" --partition "stt-checkpoint-test-$$")
if [[ ${STT_CHECKPOINT_SECURE:-0} == 1 ]]; then
  "$STT_SOURCE_DIR/deploy/security/make-keys.sh" "$WORK/keys" >"$WORK/make-keys.log" 2>&1 ||
    { cat "$WORK/make-keys.log" >&2; fail "make-keys.sh failed"; }
  args+=(--secure "$WORK/keys")
fi
declare -A pid
# SCHED_FIFO at the deployment's priorities (launch.sh --rt-priority 20), except secured: there
# the stack alone keeps the 2-core machine about 92 % busy (at 500 Hz still 88 %: the cost
# hardly follows the sample rate; where it goes is not traced yet), at the kernel's RT
# throttling limit (SCHED_FIFO may run 95 % of each second): in the CI run of 2026-12-24 it was
# held for 50 ms at the same phase of every second (251 plant stalls >= 4 ms, 1561 stale
# commands) and left the tube; a local run the same way passed with 1439 stale commands. Under
# normal scheduling nothing holds it: 4 stale commands in the same local test (docs/FAULTS.md).
rt_base=20
[[ ${STT_CHECKPOINT_SECURE:-0} == 1 ]] && rt_base=0
start() {
  local sched=()
  (( rt_base > 0 )) && sched=(--rt-priority "$(rt_priority_of "$1" "$rt_base")")
  spawn "$out/$1.console.log" "$STT_BIN_DIR/$1" "${args[@]}" "${@:2}" "${sched[@]}"
  pid[$1]=$SPAWNED_PID
}
for n in stt-world stt-obstacle-tracker stt-controller stt-plant-sim; do start "$n"; done
start stt-tube-generator --checkpoint-period "$period"
wait_ready "$out" 40 stt-world stt-obstacle-tracker stt-tube-generator stt-controller stt-plant-sim
sleep 3
kill -0 "${pid[stt-plant-sim]}" 2>/dev/null || fail "the run ended before the kill"
kill -KILL "${pid[stt-tube-generator]}"
wait "${pid[stt-tube-generator]}" 2>/dev/null
[[ -f $out/stt-tube-generator.checkpoint.db ]] || fail "no checkpoint file in the out folder"
rm -f "$out/stt-tube-generator.ready"
start stt-tube-generator --checkpoint-period "$period"
wait_ready "$out" 60 stt-tube-generator  # the restarted one
rc=0; wait_pid "${pid[stt-plant-sim]}" 600 || rc=$?
(( rc == 124 )) && fail "the run did not end after the restart"
rc_gen=0; wait_pid "${pid[stt-tube-generator]}" 30 || rc_gen=$?
(( rc == EXIT_TASK_MET || rc == EXIT_TASK_NOT_MET )) || { tail -n 5 "$out"/*.log >&2; fail "plant simulator exited $rc ($(exit_name "$rc")), expected $EXIT_TASK_MET or $EXIT_TASK_NOT_MET"; }
grep "resuming a run in progress" "$out/stt-tube-generator.log" >&2 || fail "no resume logged"
grep -q "from the checkpoint of t =" "$out/stt-tube-generator.log" || fail "the restarted generator did not resume from its checkpoint"
grep "checkpoints written" "$out/stt-tube-generator.log" >&2 || true
python3 - "$out" "$stale" "$period" "$rc" "$scenario" <<'PY' || fail "checkpoint resume"
import csv, json, math, re, sys
d, stale, period = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
plant_exit_code, scenario = int(sys.argv[4]), sys.argv[5]
def number(key):  # a scalar of the scenario's tube block
    m = re.search(rf"^\s*{key}:\s*([0-9.eE+-]+)", open(scenario).read(), re.M)
    return float(m.group(1))
k1, k2, k3, r_max = number("k1"), number("k2"), number("k3"), number("r_max")
v_c = max(k1, math.hypot(k2, k3))  # bound of |dc/dt| (header)
line = [l for l in open(f"{d}/stt-tube-generator.log") if "from the checkpoint of t =" in l][-1]
m = re.search(r"at t = ([0-9.]+) s from the checkpoint of t = ([0-9.]+) s \(centre \[([^\]]*)\] "
              r"advanced to \[([^\]]*)\]\)", line)
assert m, line
t_resume, t_ck = float(m.group(1)), float(m.group(2))
c_ck = [float(v) for v in m.group(3).split(",")]
c_adv = [float(v) for v in m.group(4).split(",")]
n = len(c_ck)
rows = list(csv.DictReader(open(f"{d}/trace.csv")))
t = [float(r["t"]) for r in rows]
c = [[float(r[f"c{i}"]) for i in range(n)] for r in rows]
x = [[float(r[f"x{i}"]) for i in range(n)] for r in rows]
dist = lambda a, b: math.sqrt(sum((p - q) ** 2 for p, q in zip(a, b)))
r = json.load(open(d + "/stack_report.json")); s = json.load(open(d + "/summary.json"))
# The kill's fault: the last "tube stale" before the restart's resume (a loaded machine may add
# short stale episodes before it and after it).
t_stale = max(float(re.match(r"t = ([0-9.]+) s", f).group(1)) for f in r["fault_log"]
              if "tube stale" in f and float(re.match(r"t = ([0-9.]+) s", f).group(1)) <= t_resume)
# The tube the plant held at the fault is the last one before the kill; it arrived at most the
# stale limit (plus a step) before t_stale.
k_stale = max(i for i in range(len(t)) if t[i] <= t_stale)
c_last, t_last = c[k_stale], t_stale - stale
# The first tube after the restart: the first row after the fault whose centre differs from it.
k_first = next(i for i in range(k_stale, len(t)) if dist(c[i], c_last) > 1e-9)
c_first, t_first = c[k_first], t[k_first]
print(f"kill: last tube t ~ {t_last:.3f} s, centre {c_last}; checkpoint t = {t_ck:.3f} s, "
      f"centre {c_ck}; restart at t = {t_resume:.3f} s: first tube at t = {t_first:.3f} s, "
      f"centre {c_first} (advanced checkpoint {c_adv}), robot x {x[k_first]}")
# The checkpoint is a tube published before the kill: its centre lies on the centre trajectory
# the plant recorded. The trace holds only the tubes the plant applied (its one-sample mailbox
# drops a tube that a newer one overwrites before a step reads it, as in bursts on a loaded
# machine), so the rows after t_ck may carry the next tubes instead. A fresh row's tube is at most
# --stale older than the row, so every fresh row within [t_ck, t_ck + stale] carries a tube of
# time within stale of t_ck, whose centre is within v_c stale (3 mm here) of the checkpoint's
# (+ 1 ms for the log's 3 decimals of t_ck, + 2e-6 m for its 6 decimals of the centre). A
# checkpoint that is not a published tube (a centre on the robot: 0.16 m off) fails this.
window = [i for i in range(k_stale + 1) if t_ck - 1e-3 <= t[i] <= t_ck + stale + 1e-3]
assert window, f"no trace row within [t_ck, t_ck + stale] = [{t_ck:.3f}, {t_ck + stale:.3f}] s"
near = min(window, key=lambda i: dist(c[i], c_ck))
bound = v_c * (stale + 1e-3) + 2e-6
print(f"checkpoint centre on the recorded centre trajectory: row t = {t[near]:.3f} s is "
      f"{dist(c[near], c_ck):.2e} m off (<= v_c (stale + 1 ms) + 2e-6 m = {bound:.2e} m)")
assert dist(c[near], c_ck) <= bound, "the checkpoint's centre is no tube of the trace before the kill"
# The writer thread writes every period, each write an SQLite commit to the out folder's disk:
# the checkpoint at the kill is at most a period plus the write in progress and the one before
# it older than the last tube. A write's cost is the machine's (tens of ms idle, 0.9 s seen in a
# secured run with the suite running two tests on 2 cores), so the allowance is the slowest
# write the restarted generator measured on the same machine (its exit line).
stats = [l for l in open(f"{d}/stt-tube-generator.log") if "checkpoints written" in l]
m_w = re.search(r"max ([0-9.]+) ms per write", stats[-1]) if stats else None
slowest_write = float(m_w.group(1)) / 1e3 if m_w else 0.0
allowed = period + 2.0 * slowest_write + 0.05
assert t_ck <= t_stale and t_last - t_ck <= allowed, \
    (f"checkpoint {t_last - t_ck:.3f} s older than the last tube (period {period} s + 2 x the "
     f"slowest write {slowest_write:.3f} s + 0.05 s)")
print(f"checkpoint {t_last - t_ck:.3f} s older than the last tube <= {allowed:.3f} s "
      f"(period {period} s, slowest write {slowest_write:.3f} s)")
bound = v_c * (t_first - t_last) + 1e-3
jump = dist(c_first, c_last)
print(f"|c_first - c_last| = {jump:.4f} m <= v_c (t_first - t_last) + 1 mm = {bound:.4f} m "
      f"(v_c = {v_c:.3f} m/s, r_max = {r_max} m)")
assert jump <= bound, "the first tube after the restart does not continue the last one"
# The first tube is the advanced checkpoint (it was evaluated at t_resume; the plant may apply it
# a few steps later: the centre moves at most v_c per s).
assert dist(c_first, c_adv) <= v_c * max(t_first - t_resume, 0.0) + 1e-5, "first tube is not the advanced checkpoint"
print(f"the plant applied the restarted generator's first tube {t_first - t_resume:.3f} s after "
      f"the resume (<= --stale + 0.2 s = {stale + 0.2:.3f} s)")
assert t_first - t_resume <= stale + 0.2, "the plant did not take the restarted generator's tube at once"
print(f"|c_adv - x| at the resume: {dist(c_adv, x[next(i for i in range(len(t)) if t[i] >= t_resume)]):.4f} m")
print("summary:", {k: s[k] for k in ("reached", "max_tau_ratio", "tube_exits", "collisions", "unmet")})
assert s["max_tau_ratio"] <= 1.0, "input bound violated"
assert s["reached"] and s["tube_exits"] == 0 and s["collisions"] == 0, "task not met"
if plant_exit_code != 0:
    assert s["unmet"] == ["certificate exceeded: funnel"], f"unmet beyond the funnel: {s['unmet']}"
    assert s["certificate"]["funnel"]["t"] >= t_stale, "funnel exceeded before the outage"
PY
# The restarted generator ends with the run (exit 0) when run control's end reaches it. Known gap
# (docs/FAULTS.md, "A restarted tube generator resumes"): a restarted generator that heard
# nothing at all on run control (seen secured only: the plant's reliable writer never delivered
# to the restarted reader, and the plant logged the end unacknowledged) takes the plant's exit for
# its loss and ends with a fault after --stale-fault. Accepted only in exactly that case, and
# printed; any other exit code or fault fails.
gen_log=$out/stt-tube-generator.log
if (( rc_gen != 0 )); then
  tail -n 20 "$gen_log" >&2
  if (( rc_gen == EXIT_FAULT )) && grep -q "run control's start not heard" "$gen_log" &&
     ! grep -q -e "run control: run started" -e "run ended (" "$gen_log" &&
     [[ $(grep -c "\[error\]" "$gen_log") == 1 ]] &&
     grep -q "\[error\] fault: inputs stale .*: plant state: writer liveliness lost" "$gen_log" &&
     grep -q "end of the run was not acknowledged" "$out/stt-plant-sim.log"; then
    echo "KNOWN GAP: the restarted generator heard nothing on run control, so the plant's exit was its loss (exit 4 after --stale-fault; docs/FAULTS.md)"
  else
    fail "restarted tube generator exited $rc_gen ($(exit_name "$rc_gen"))"
  fi
fi
no_command_beyond_bound "$out"
echo "PASS tube checkpoint resume (plant exit $rc)"
