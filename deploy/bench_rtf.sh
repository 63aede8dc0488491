#!/usr/bin/env bash
# Real-time factor of the in-process closed loop (stt-sim) on the shipped case studies.
#
# Usage: deploy/bench_rtf.sh [BUILD_DIR]      (default: <repo>/build)
#   env STT_BENCH_KEEP=DIR keeps the run folders in DIR instead of a temporary folder.
#
# Method:
#   - Each scenario runs once, sequentially (one process at a time), as
#       stt-sim SCENARIO --quiet --trace-every 100 --out <tmp>/<scenario>
#     so trace.csv holds every 100th step; obstacles.csv uses stt-sim's default decimation.
#   - "wall(proc)" is the whole process: start-up, YAML load, feasibility check, the loop and
#     writing the outputs, measured here with date +%s%N around the command.
#   - "wall(loop)" is summary.json "wall_time": RunClosedLoop only, i.e. the simulation loop
#     including its per-step callback that streams the (decimated) trace.csv/obstacles.csv rows,
#     but not process start-up, YAML load, the feasibility check or writing summary.json.
#   - RTF = sim_time / wall, for both: RTF(proc) = sim_time / wall(proc), RTF(loop) = sim_time /
#     wall(loop). sim_time ends early once the state has settled in T (sim.settle_time).
#   - reached, reach_time, max_tau_ratio are read from summary.json; "exit" is stt-sim's exit
#     status (see services/tools/stt_sim: 0 task met; 3 ran but the task was not met, e.g.
#     |tau_i| > tau_max_i for the unbounded RT-STT baseline, which is expected; 1 infeasible
#     design refused; 2 malformed scenario). The script fails only when a run leaves no
#     summary.json.
#   The machine may be shared; single runs are noisy (repeat for medians).
set -euo pipefail

source "$(dirname "${BASH_SOURCE[0]}")/lib/bench.sh"
bench_init "${1:-}"
bench_require stt-sim
sim="${build}/bin/stt-sim"
bench_out_root rtf

scenarios=(mobile_robot_2d quadrotor_3d spacecraft_attitude comparison_input_constrained
           comparison_rt_stt)

printf '%-30s %10s %11s %11s %10s %10s %8s %12s %14s %5s\n' scenario sim_time_s wall_proc_s \
  wall_loop_s RTF_proc RTF_loop reached reach_time_s max_tau_ratio exit
status=0
for s in "${scenarios[@]}"; do
  yaml="${repo}/deploy/scenarios/${s}.yaml"
  out="${out_root}/${s}"
  rm -rf "${out}"
  t0=$(date +%s%N)
  rc=0
  "${sim}" "${yaml}" --quiet --trace-every 100 --out "${out}" >"${out_root}/${s}.log" 2>&1 || rc=$?
  t1=$(date +%s%N)
  if [[ ! -f "${out}/summary.json" ]]; then
    printf '%-30s %s\n' "${s}" "no summary.json (stt-sim exit ${rc}):"
    sed 's/^/    /' "${out_root}/${s}.log"
    status=1
    continue
  fi
  "${py}" - "${out}/summary.json" "${s}" "$(((t1 - t0) / 1000))" "${rc}" <<'EOF'
import json, sys
path, name, wall_us, rc = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
s = json.load(open(path))
sim_t = float(s.get("sim_time", float("nan")))
wall_p = wall_us * 1e-6
wall_l = float(s.get("wall_time", float("nan")))
rtf = lambda w: sim_t / w if w > 0 else float("inf")
rt = s.get("reach_time")
print("%-30s %10.2f %11.3f %11.3f %10.1f %10.1f %8s %12s %14.4f %5s" % (
    name, sim_t, wall_p, wall_l, rtf(wall_p), rtf(wall_l),
    "yes" if s.get("reached") else "no",
    "%.3f" % rt if isinstance(rt, (int, float)) and s.get("reached") else "-",
    float(s.get("max_tau_ratio", float("nan"))), rc))
EOF
done
exit "${status}"
