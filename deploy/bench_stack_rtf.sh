#!/usr/bin/env bash
# Lockstep real-time factor of the distributed stack (4 Fast DDS processes) beside the in-process
# closed loop stt-sim, on the same truncated scenario.
#
# Usage: deploy/bench_stack_rtf.sh [BUILD_DIR] [DURATION_S]
#          BUILD_DIR   default <repo>/build (needs bin/stt-sim and the four stt-* services)
#          DURATION_S  simulated seconds, default 20
#   env STT_BENCH_KEEP=DIR    keep the run folders in DIR
#       STT_BENCH_DOMAIN      DDS domain of the stack run (default 95)
#       STT_BENCH_REPS        repetitions of each (default 1; medians are printed when > 1)
#
# Method: deploy/scenarios/mobile_robot_2d.yaml copied with sim.duration = DURATION_S (lockstep,
# as shipped); each repetition runs, one after the other,
#   stt-sim COPY --quiet --out <tmp>/sim_<i>
#   deploy/launch.sh COPY --domain D --out <tmp>/stack_<i>      (loopback profile, lockstep)
# with the default outputs of both (full-rate trace.csv). Two walls each:
#   "proc":  the whole command, measured here with date +%s%N (for the stack: process start-up,
#            DDS discovery and matching of the 4 processes, the run, shutdown and SHM cleanup);
#   "loop":  summary.json "wall_time" (stt-sim: RunClosedLoop; the stack: the plant simulator's
#            stepping loop, from the run-started event to the last step).
# RTF = sim_time / wall; "ratio" = stack wall / stt-sim wall. Both runs also must give the same
# trace (the lockstep_equality test checks that bit for bit); here only sim_time and steps are
# compared. Single runs on a shared machine are noisy; use STT_BENCH_REPS for medians.
source "$(dirname "${BASH_SOURCE[0]}")/lib/bench.sh"
bench_init "${1:-}"
duration="${2:-20}"
domain="${STT_BENCH_DOMAIN:-95}"
reps="${STT_BENCH_REPS:-1}"
bench_number DURATION_S "${duration}"
bench_require stt-sim stt-world stt-plant-sim stt-controller stt-tube-generator stt-obstacle-tracker
bench_out_root stack-rtf
scenario="${out_root}/mobile_robot_2d_${duration}s.yaml"
bench_scenario "${scenario}" "${duration}"

rows="${out_root}/rows.txt"
: >"${rows}"
for ((i = 1; i <= reps; ++i)); do
  rm -rf "${out_root}/sim_${i}" "${out_root}/stack_${i}"
  t0=$(date +%s%N)
  "${build}/bin/stt-sim" "${scenario}" --quiet --out "${out_root}/sim_${i}" >"${out_root}/sim_${i}.log" 2>&1
  sim_rc=$?
  t1=$(date +%s%N)
  STT_BIN_DIR="${build}/bin" "${here}/launch.sh" "${scenario}" --domain "${domain}" --profile "${profile}" \
    --out "${out_root}/stack_${i}" >"${out_root}/stack_${i}.log" 2>&1
  stack_rc=$?
  t2=$(date +%s%N)
  for f in "${out_root}/sim_${i}/summary.json" "${out_root}/stack_${i}/summary.json"; do
    [[ -f "${f}" ]] || { echo "bench_stack_rtf.sh: ${f} missing (exit codes: stt-sim ${sim_rc}, launch.sh ${stack_rc})" >&2; exit 1; }
  done
  echo "${out_root}/sim_${i}/summary.json $(((t1 - t0) / 1000)) ${sim_rc} ${out_root}/stack_${i}/summary.json $(((t2 - t1) / 1000)) ${stack_rc}" >>"${rows}"
done

"${py}" - "${rows}" <<'EOF'
import json, statistics, sys
runs = []
for line in open(sys.argv[1]):
    sp, sw, src, kp, kw, krc = line.split()
    s, k = json.load(open(sp)), json.load(open(kp))
    runs.append(dict(sim_t=float(s["sim_time"]), steps=s.get("steps"), k_steps=k.get("steps"),
                     k_sim_t=float(k["sim_time"]), sim_proc=int(sw) * 1e-6,
                     sim_loop=float(s["wall_time"]), stack_proc=int(kw) * 1e-6,
                     stack_loop=float(k["wall_time"]), rc=(src, krc)))
print("%-4s %9s %9s %12s %12s %14s %14s %8s %8s %9s %9s %7s" % (
    "run", "sim_t_s", "steps", "sim_proc_s", "sim_loop_s", "stack_proc_s", "stack_loop_s",
    "RTF_sim", "RTF_stk", "ratio_pr", "ratio_lp", "exits"))
for i, r in enumerate(runs, 1):
    same = "" if (r["sim_t"], r["steps"]) == (r["k_sim_t"], r["k_steps"]) else \
        "  (stack sim_time %s, steps %s differ!)" % (r["k_sim_t"], r["k_steps"])
    print("%-4d %9.3f %9s %12.3f %12.3f %14.3f %14.3f %8.1f %8.2f %9.1f %9.1f %7s%s" % (
        i, r["sim_t"], r["steps"], r["sim_proc"], r["sim_loop"], r["stack_proc"], r["stack_loop"],
        r["sim_t"] / r["sim_loop"], r["sim_t"] / r["stack_loop"], r["stack_proc"] / r["sim_proc"],
        r["stack_loop"] / r["sim_loop"], "/".join(r["rc"]), same))
if len(runs) > 1:
    m = lambda k: statistics.median(r[k] for r in runs)
    print("median: stt-sim proc %.3f s, loop %.3f s; stack proc %.3f s, loop %.3f s; "
          "RTF stt-sim %.1f, stack %.2f; ratio proc %.1f, loop %.1f" % (
              m("sim_proc"), m("sim_loop"), m("stack_proc"), m("stack_loop"),
              runs[0]["sim_t"] / m("sim_loop"), runs[0]["sim_t"] / m("stack_loop"),
              m("stack_proc") / m("sim_proc"), m("stack_loop") / m("sim_loop")))
EOF
