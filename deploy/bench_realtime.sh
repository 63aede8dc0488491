#!/usr/bin/env bash
# The realtime issue's figures in one command, each beside the raw Fast DDS ping-pong of the same
# run: (1) deploy/bench_latency.sh (realtime sense-to-act p50/p99 vs the raw round trip, the
# fraction of states answered, the readers' requested-deadline misses), then (2)
# deploy/bench_stack_rtf.sh (lockstep stack vs stt-sim, real-time factors), then (3) the lockstep
# wall time per step beside the sum of its hops' raw one-way latency: a lockstep step is five
# DDS hops in sequence (plant -> plant_state -> stt-world -> measurements -> tracker -> estimates
# -> tube generator -> tube -> controller -> command -> plant; the plant state reaches the tube
# generator and the controller in parallel with the first hops), so the raw floor is 5 x the
# ping-pong's one-way p50; the same floor with data-sharing delivery (bench_latency.sh part c)
# is printed beside it.
#
# Usage: deploy/bench_realtime.sh [BUILD_DIR] [REALTIME_S] [LOCKSTEP_S]   (defaults build 60 10)
#   env as deploy/bench_latency.sh and deploy/bench_stack_rtf.sh; STT_BENCH_KEEP=DIR keeps both.
# Run it under the loopback guard (no-offhost-traffic -- deploy/bench_realtime.sh ...).
source "$(dirname "${BASH_SOURCE[0]}")/lib/bench.sh"
bench_init "${1:-}"
rt_s="${2:-60}"
ls_s="${3:-10}"
bench_out_root realtime
root="${out_root}"
echo "== load average before: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores"
STT_BENCH_KEEP="${root}/latency" "${here}/bench_latency.sh" "${build}" "${rt_s}" || exit 1
STT_BENCH_KEEP="${root}/rtf" "${here}/bench_stack_rtf.sh" "${build}" "${ls_s}" || exit 1
echo "== (3) lockstep wall per step vs 5 raw one-way hops (ping-pong of part 1)"
"${py}" - "${root}/latency/pingpong.json" "${root}/latency/pingpong_datasharing.json" \
  "${root}/rtf/stack_1/summary.json" "${root}/rtf/sim_1/summary.json" <<'PY'
import json, sys
p, d, k, s = (json.load(open(f)) for f in sys.argv[1:5])
hops = 5
one_way, one_way_ds = p["one-way_ping"]["p50"], d["one-way_ping"]["p50"]
per_step = k["wall_time"] / k["steps"] * 1e6
sim_step = s["wall_time"] / s["steps"] * 1e6
print("lockstep stack %.1f us/step (loop wall %.2f s, %d steps); raw one-way p50 %.1f us, "
      "%d hops %.1f us; ratio %.2f; stt-sim %.2f us/step" % (
          per_step, k["wall_time"], k["steps"], one_way, hops, hops * one_way,
          per_step / (hops * one_way), sim_step))
print("with data-sharing delivery: one-way p50 %.1f us, %d hops %.1f us (%.2f of the transport's)"
      % (one_way_ds, hops, hops * one_way_ds, one_way_ds / one_way))
PY
echo "== load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
