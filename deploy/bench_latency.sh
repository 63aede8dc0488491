#!/usr/bin/env bash
# Realtime sense-to-act latency and deadline misses of the distributed stack, next to a raw
# Fast DDS ping-pong of the same message types, sizes, transports and QoS, measured in one go.
#
# Usage: deploy/bench_latency.sh [BUILD_DIR] [DURATION_S]
#          BUILD_DIR   default <repo>/build (needs bin/stt-* and bin/stt_dds_pingpong)
#          DURATION_S  simulated = wall seconds of the realtime stack run, default 30 (600 for
#                      the 10-minute deadline-miss run)
#   env STT_BENCH_KEEP=DIR         keep the run folders (stack outputs, logs) in DIR
#       STT_BENCH_STACK_DOMAIN     DDS domain of the stack run (default 93)
#       STT_BENCH_PINGPONG_DOMAIN  DDS domain of the ping-pong (default 94)
#       STT_BENCH_PINGPONG_SAMPLES measured round trips at 1 kHz (default 20000)
#       STT_BENCH_RT_PRIORITY      SCHED_FIFO base priority of the stack (launch.sh --rt-priority:
#                                  the plant and the controller one above)
#                                  and of the ping-pong (chrt -f), default 20; 0: normal
#                                  scheduling for both
#
# Method:
#   (a) deploy/scenarios/mobile_robot_2d.yaml copied with sim.duration = DURATION_S and
#       sim.settle_time = DURATION_S + 10 (so the run never ends early on settling: it lasts the
#       full duration), run as `deploy/launch.sh COPY --realtime --domain 93` (loopback profile,
#       deploy/profiles/loopback.xml). The plant simulator stamps each state publish
#       (steady_clock before DataWriter::write) by seq and takes, for each seq, the first arrival
#       (listener time) of a command with that seq; stack_report.json "latency_us" has count,
#       mean, p50, p99, max (1 us histogram bins) and "deadline_missed" the readers'
#       requested-deadline misses (the plant's own at the end; the other processes' from their
#       last health message, <= 1 s old). The controller's final counts are in its log.
#   (b) build/bin/stt_dds_pingpong on another domain, after the stack has stopped (never
#       concurrently): PlantState ping from one process, Command pong from a second process,
#       same profile file, the stack's realtime QoS profiles, 1 kHz.
#   (c) the same ping-pong with --delivery datasharing right after (b): Fast DDS's data-sharing
#       delivery (the types declared bounded, data-sharing ON), the evaluation of what it would
#       buy the stack's same-host hops (docs/BENCHMARKS.md "Data-sharing delivery").
#   (d) cyclictest (Debian rt-tests) during (a), from before the launch to the stack's exit: one
#       bare SCHED_FIFO thread two priorities above the stack's base (one above the plant),
#       waking every 1 ms, --laptop (it leaves /dev/cpu_dma_latency alone, as the stack does).
#       Above the stack, it takes it about 5 us per ms and sees what this machine does to a
#       1 kHz thread in the same window: its late wakes are stalls of the machine (hypervisor,
#       kernel), not of the stack. They are printed beside the plant loop's own
#       (stack_report.json "plant_loop"): stalls of >= 1 ms and >= 4 ms (with the plant state's
#       5 ms requested deadline, a plant step woken 4 ms late is a deadline miss at every
#       reader, whatever the stack does). cyclictest skips the cycles a stall covered, so each
#       of its late samples is one stall; the plant runs the covered steps back to back and
#       counts the run once.
#   The stack's sense-to-act path is two DDS hops (state, command) plus the controller's wake-up
#   on the state's arrival and its computation, so the like-for-like raw figure is the
#   ping-pong's round trip; rtt/2 and the one-way hop are printed beside it.
#   Single runs on whatever machine this is; run it under the loopback guard
#   (no-offhost-traffic -- deploy/bench_latency.sh ...) to prove that nothing leaves loopback.
source "$(dirname "${BASH_SOURCE[0]}")/lib/bench.sh"
bench_init "${1:-}"
duration="${2:-30}"
stack_domain="${STT_BENCH_STACK_DOMAIN:-93}"
pp_domain="${STT_BENCH_PINGPONG_DOMAIN:-94}"
pp_samples="${STT_BENCH_PINGPONG_SAMPLES:-20000}"
rt_priority="${STT_BENCH_RT_PRIORITY:-20}"
pp_sched=()
(( rt_priority > 0 )) && pp_sched=(chrt -f "${rt_priority}")
bench_number DURATION_S "${duration}"
bench_require stt-world stt-plant-sim stt-controller stt-tube-generator stt-obstacle-tracker stt_dds_pingpong
bench_out_root latency
scenario="${out_root}/mobile_robot_2d_rt${duration}.yaml"
bench_scenario "${scenario}" "${duration}" "$("${py}" -c "print(float('${duration}') + 10.0)")"

echo "== (a) stack, realtime, ${duration} s, domain ${stack_domain}"
rm -rf "${out_root}/stack"
# (d) The machine's own timer during the stack's run: cyclictest above the stack.
cyclic="${out_root}/cyclictest.txt"
rm -f "${cyclic}"
cyclic_pid=""
if command -v cyclictest >/dev/null; then
  cyclic_sched=()
  (( rt_priority > 0 )) && cyclic_sched=(-p "$((rt_priority + 2))")
  echo "   (d) beside it: cyclictest at 1 kHz, ${cyclic_sched[*]:-normal scheduling}"
  # --laptop: leave /dev/cpu_dma_latency alone, as the stack does (cyclictest would otherwise
  # forbid deep C-states and measure a better machine than the stack runs on).
  cyclictest -m --laptop "${cyclic_sched[@]}" -i 1000 -q -h 20000 >"${cyclic}" 2>&1 &
  cyclic_pid=$!
  trap '[[ -n ${cyclic_pid} ]] && kill "${cyclic_pid}" 2>/dev/null; [[ -z ${STT_BENCH_KEEP:-} ]] && rm -rf "${out_root}"' EXIT
else
  echo "   (d) cyclictest not installed (Debian rt-tests, deploy/install-deps.sh): no machine baseline"
fi
t0=$(date +%s%N)
STT_BIN_DIR="${build}/bin" "${here}/launch.sh" "${scenario}" --realtime --domain "${stack_domain}" \
  --profile "${profile}" --out "${out_root}/stack" --rt-priority "${rt_priority}" \
  >"${out_root}/launch.log" 2>&1
stack_rc=$?
t1=$(date +%s%N)
if [[ -n ${cyclic_pid} ]]; then
  kill -INT "${cyclic_pid}" 2>/dev/null  # cyclictest prints its histogram on SIGINT
  wait "${cyclic_pid}" 2>/dev/null
  cyclic_pid=""
fi
echo "launch.sh exit ${stack_rc} (0 task met, 3 task not met: expected for runs shorter than ~110 s), wall $(((t1 - t0) / 1000000)) ms"
report="${out_root}/stack/stack_report.json"
if [[ ! -f "${report}" ]]; then
  echo "bench_latency.sh: no stack_report.json; launch.log:" >&2
  sed 's/^/    /' "${out_root}/launch.log" >&2
  exit 1
fi
grep -h "requested-deadline" "${out_root}/stack/stt-controller.log" 2>/dev/null | sed 's/^/controller log: /'

# pingpong NAME [ARGS...]: stt_dds_pingpong with ARGS into ${out_root}/NAME.json; exits on failure.
pingpong() {
  local name=$1 rc
  shift
  "${pp_sched[@]}" "${build}/bin/stt_dds_pingpong" --profile "${profile}" --domain "${pp_domain}" \
    --samples "${pp_samples}" "$@" --json "${out_root}/${name}.json" 2>"${out_root}/${name}.err"
  rc=$?
  if [[ ${rc} -ne 0 || ! -f "${out_root}/${name}.json" ]]; then
    echo "bench_latency.sh: stt_dds_pingpong $* failed (${rc}):" >&2
    sed 's/^/    /' "${out_root}/${name}.err" >&2
    exit 1
  fi
}
echo "== (b) stt_dds_pingpong, ${pp_samples} round trips at 1 kHz, domain ${pp_domain}"
pingpong pingpong
echo "== (c) stt_dds_pingpong --delivery datasharing, ${pp_samples} round trips at 1 kHz"
pingpong pingpong_datasharing --delivery datasharing

echo "== side by side (us)"
"${py}" - "${report}" "${out_root}/pingpong.json" "${out_root}/pingpong_datasharing.json" \
  "${cyclic}" <<'EOF'
import json, os, sys
r = json.load(open(sys.argv[1]))
p = json.load(open(sys.argv[2]))
d = json.load(open(sys.argv[3]))
cyclic_path = sys.argv[4]
lat = r.get("latency_us", {})
dm = r.get("deadline_missed", {})
print("stack: %s samples of %s steps (unmatched %s), overflow %s; stale commands %s, dropped %s,"
      " faults %s" % (lat.get("count"), r.get("steps"), r.get("latency_unmatched"),
                      lat.get("overflow"), r.get("stale_commands"), r.get("dropped_messages"),
                      r.get("faults")))
steps = r.get("steps") or 0
print("states answered by a command (first command of each seq before the plant's next step): "
      "%s of %s = %.4f" % (lat.get("count"), steps, (lat.get("count") or 0) / steps if steps else 0))
print("deadline misses: plant-sim readers %s; last health of each process %s" %
      (json.dumps(dm.get("stt-plant-sim")), json.dumps(dm.get("last_health"))))
pl = r.get("plant_loop", {})
wl, wk = pl.get("wake_late_us", {}), pl.get("work_us", {})
print("plant loop (the run's clock): wake late p50 %s p99 %s max %s us; step work p50 %s p99 %s "
      "max %s us; overruns (work past the next step) %s" % (
          wl.get("p50"), wl.get("p99"), wl.get("max"), wk.get("p50"), wk.get("p99"),
          wk.get("max"), pl.get("overruns")))
def cyclictest(path):
    """cyclictest -q -h histogram: (count, p50, p99, max, >= 1 ms, >= 4 ms) in us, or None."""
    if not os.path.exists(path):
        return None
    bins, overflow, maximum = [], 0, None
    for line in open(path):
        f = line.split()
        if line.startswith("# Histogram Overflows:"):
            overflow = int(f[-1])
        elif line.startswith("# Max Latencies:"):
            maximum = int(f[-1])
        elif len(f) == 2 and f[0].isdigit():
            bins.append((int(f[0]), int(f[1])))
    n = sum(c for _, c in bins) + overflow
    if n == 0:
        return None
    def quantile(q):
        seen = 0
        for us, c in bins:
            seen += c
            if seen >= q * n:
                return us
        return maximum
    above = lambda t: sum(c for us, c in bins if us >= t) + overflow
    return n, quantile(0.5), quantile(0.99), maximum, above(1000), above(4000)
c = cyclictest(cyclic_path)
print("wake-up lateness of the plant's loop vs a bare 1 kHz timer thread (cyclictest) at its "
      "priority, us:")
print("%-22s %10s %8s %8s %8s %14s %14s" % ("", "wakes", "p50", "p99", "max",
                                             "stalls >= 1 ms", "stalls >= 4 ms"))
print("%-22s %10s %8s %8s %8s %14s %14s" % ("plant loop (stack)", wl.get("count"), wl.get("p50"),
                                             wl.get("p99"), wl.get("max"),
                                             pl.get("stalls_at_least_1ms"),
                                             pl.get("stalls_at_least_4ms")))
if c:
    print("%-22s %10d %8d %8d %8d %14d %14d" % (("cyclictest (machine)",) + c))
else:
    print("cyclictest (machine): not measured")
uw = r.get("unanswered_window_us", {})
print("unanswered states: %s in %s runs of consecutive states; the time they had (send to the "
      "plant's next read) p50 %s max %s us; with less than half a period (the plant catching up "
      "after a stall): %s" % (uw.get("count"), uw.get("runs"), uw.get("p50"), uw.get("max"),
                              uw.get("under_half_period")))
full = (uw.get("count") or 0) - (uw.get("under_half_period") or 0)
print("  with a full window: %d of %d states = %.5f; raw ping-pong round trips of at least one "
      "period: %s of %s = %.5f" % (full, steps, full / steps if steps else 0,
                                   p["rtt"].get("at_least_period"), p["rtt"]["count"],
                                   (p["rtt"].get("at_least_period") or 0) / p["rtt"]["count"]
                                   if p["rtt"]["count"] else 0))
print("%-6s %14s %14s %10s %12s %14s" % ("stat", "stack s->a", "dds rtt", "ratio", "dds rtt/2",
                                         "dds one-way"))
for k in ("mean", "p50", "p99", "max"):
    s, rt, h, o = lat.get(k), p["rtt"][k], p["rtt/2"][k], p["one-way_ping"][k]
    ratio = "%.2f" % (s / rt) if s is not None and rt else "-"
    print("%-6s %14s %14.1f %10s %12.1f %14.1f" % (k, s, rt, ratio, h, o))
print("data-sharing delivery vs the transport (SHM), same ping-pong, same run:")
print("%-6s %16s %16s %10s %18s %18s %10s" % ("stat", "rtt transport", "rtt datasharing", "ratio",
                                               "one-way transport", "one-way datasharing",
                                               "ratio"))
for k in ("mean", "p50", "p99", "max"):
    a, b = p["rtt"][k], d["rtt"][k]
    oa, ob = p["one-way_ping"][k], d["one-way_ping"][k]
    print("%-6s %16.1f %16.1f %10.2f %18.1f %18.1f %10.2f" % (k, a, b, b / a if a else 0, oa, ob,
                                                               ob / oa if oa else 0))
EOF
exit 0
