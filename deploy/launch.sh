#!/usr/bin/env bash
# Runs the distributed STT stack: the stages stt-obstacle-tracker, stt-tube-generator and
# stt-controller, the obstacle source stt-world, and a plant (docs/BRIDGE.md), over Fast DDS with
# the loopback profile by default.
#
#   deploy/launch.sh SCENARIO [--plant PLANT] [--realtime] [--rt-priority P] [--out DIR]
#                    [--profile XML] [--domain ID] [--timeout S] [--secure DIR]
#                    [--partition NAME] [--restart-stages N] [--record BAG]
#                    [-- EXTRA ARGS FOR EVERY PROCESS]
#
# --plant: sim (default) the Bullet simulator stt-plant-sim, which ends the run and writes its
# outputs; none: only the stages and the world, for a plant started elsewhere (runs until
# interrupted); diffdrive: stt-diffdrive-bridge for a ROS 2 differential-drive robot on
# rt/cmd_vel and rt/odom; diffdrive-sim: that bridge and the Bullet robot stt-diffdrive-sim; any
# other value is a command line run as the plant (with --scenario, --profile, --domain,
# --partition, --out appended; its exit code is the run's). Without the simulator the run ends
# when the plant process exits (Ctrl-C to stop it).
#
# --rt-priority P (realtime): every process under SCHED_FIFO, the sense-to-act loop above the
# tube chain: the plant (simulator, diff-drive bridge and robot) and stt-controller at P + 1,
# stt-world, stt-obstacle-tracker and stt-tube-generator at P. A state reaches the controller,
# the tube generator and the world at once; on 2 cores the controller then waited for them
# (sense-to-act p50 234 us, p99 486 us; with the loop above them 150 us and 296 us, the raw
# round trip 100 and 200 us: docs/BENCHMARKS.md). A foreign plant command sets its own.
# --secure DIR: DDS-Security (authenticated, encrypted, access-controlled; docs/SECURITY.md) with
# the files of deploy/security/make-keys.sh DIR; every process loads its own identity from it.
# Every process joins the run's own DDS partition (default: stt-<host>-<pid of this script>), so
# two launches on one domain never see each other's samples (docs/FAULTS.md). --restart-stages N
# (realtime): a stage that dies while the plant runs is started again, at most N times each.
# When the plant simulator itself dies without an exit code (a signal), the run is a fault
# (exit 4): no summary.json, the reason in <out>/launch_fault.txt.
# --record BAG: stt-record records every rt/ topic of the run into the ROS 2 bag folder BAG
# (created; docs/RECORDING.md), started before the stack and stopped (SIGINT) after it;
# $STT_RECORD_ARGS adds options of stt-record (e.g. "--batch-ms 50 --exclude /stt/health"; the
# plant waits until the recorder matched each of its writers, so keep its topics recorded).
# With --secure the recorder is secured too: DIR needs an stt-record identity (make-keys.sh
# --identity stt-record "" TOPICS; docs/RECORDING.md).
#
# $STT_DIFFDRIVE_SIM_ARGS adds options of stt-diffdrive-sim (--plant diffdrive-sim; tests: e.g.
# "--odom-faults 4").
# Binaries come from $STT_BIN_DIR (default: build/bin under the repository). Each process logs
# into the output folder (<name>.log from the process, <name>.console.log for its stdout/stderr);
# the plant simulator writes summary.json, trace.csv, obstacles.csv and stack_report.json there.
# Exit code: the plant simulator's, the same table as stt-sim's (deploy/lib/processes.sh): 0 task
# met, 1 infeasible design refused, 2 malformed scenario/options/profile, 3 run finished without
# meeting the task, 4 fault (stage timeout, DDS error, I/O error, stopped by a signal); 130 when
# interrupted. SIGINT/SIGTERM stop every process this script started (by PID), wait for them and
# remove the Fast DDS shared-memory files they left behind (only files created during this run
# whose lock no live process holds).
set -uo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
PROCESSES_LOG_PREFIX=launch.sh
source "$here/lib/processes.sh"  # EXIT_*, spawn, reap_all, shm_snapshot, shm_cleanup
root=$(dirname "$here")
bin_dir=${STT_BIN_DIR:-$root/build/bin}
profile=$here/profiles/loopback.xml
domain=0
out=""
realtime=()
secure=()
timeout=5
partition=""
restarts=0
rt_priority=0
extra=()
plant=sim
record=""

usage() { sed -n '2,/^[^#]/s/^# \{0,1\}//p' "${BASH_SOURCE[0]}" >&2; exit "$EXIT_CONFIG"; }
(( $# >= 1 )) || usage
scenario=""
while (( $# )); do
  case $1 in
    --realtime) realtime=(--realtime); shift ;;
    --plant) plant=${2:?--plant needs sim, none, diffdrive, diffdrive-sim or a command}; shift 2 ;;
    --out) out=${2:?--out needs a folder}; shift 2 ;;
    --profile) profile=${2:?--profile needs a file}; shift 2 ;;
    --domain) domain=${2:?--domain needs an id}; shift 2 ;;
    --timeout) timeout=${2:?--timeout needs seconds}; shift 2 ;;
    --secure) secure=(--secure "${2:?--secure needs the folder of make-keys.sh}"); shift 2 ;;
    --partition) partition=${2:?--partition needs a name}; shift 2 ;;
    --restart-stages) restarts=${2:?--restart-stages needs a count}; shift 2 ;;
    --rt-priority) rt_priority=${2:?--rt-priority needs a SCHED_FIFO priority}; shift 2 ;;
    --record) record=${2:?--record needs a bag folder}; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    -h|--help) usage ;;
    -*) echo "launch.sh: unknown option $1" >&2; usage ;;
    *) [[ -z $scenario ]] || { echo "launch.sh: one scenario only" >&2; usage; }; scenario=$1; shift ;;
  esac
done
[[ -n $scenario ]] || usage
if [[ $rt_priority != 0 ]]; then
  [[ $rt_priority =~ ^[0-9]+$ ]] && (( rt_priority >= 1 && rt_priority <= 98 )) ||
    { echo "launch.sh: --rt-priority $rt_priority is outside 1..98 (the loop runs at P + 1 <= 99)" >&2; exit "$EXIT_CONFIG"; }
  (( ${#realtime[@]} )) || { echo "launch.sh: --rt-priority needs --realtime" >&2; exit "$EXIT_CONFIG"; }
  for a in "${extra[@]}"; do
    [[ $a == --rt-priority* ]] && { echo "launch.sh: --rt-priority given both to launch.sh and after --" >&2; exit "$EXIT_CONFIG"; }
  done
fi
[[ -f $scenario ]] || { echo "launch.sh: scenario '$scenario' not found" >&2; exit "$EXIT_CONFIG"; }
[[ -f $profile ]] || { echo "launch.sh: DDS profile '$profile' not found" >&2; exit "$EXIT_CONFIG"; }
if (( ${#secure[@]} )); then
  [[ -d ${secure[1]} ]] || { echo "launch.sh: --secure folder '${secure[1]}' not found" >&2; exit "$EXIT_CONFIG"; }
  secure[1]=$(cd "${secure[1]}" && pwd)
fi
# The stack's processes (each writes <out>/<name>.ready once matched) and the one whose exit ends
# the run (`main`; empty: none, the run lasts until interrupted).
names=(stt-world stt-obstacle-tracker stt-tube-generator stt-controller)
plant_cmd=()
wait_longer=()  # --plant none: the stages wait for the external plant as long as it takes
case $plant in
  sim) names+=(stt-plant-sim); main=stt-plant-sim ;;
  none) main=""; wait_longer=(--match-timeout 1e9) ;;
  diffdrive) names+=(stt-diffdrive-bridge); main=stt-diffdrive-bridge ;;
  diffdrive-sim) names+=(stt-diffdrive-sim stt-diffdrive-bridge); main=stt-diffdrive-bridge ;;
  *) read -r -a plant_cmd <<<"$plant"; main=plant ;;
esac
for n in "${names[@]}"; do
  [[ -x $bin_dir/$n ]] || { echo "launch.sh: $bin_dir/$n missing (build it or set STT_BIN_DIR)" >&2; exit "$EXIT_CONFIG"; }
done
[[ -n $out ]] || out=$root/runs/$(basename "${scenario%.*}")-$(date +%Y%m%d-%H%M%S)
mkdir -p "$out" || exit "$EXIT_FAULT"
out=$(cd "$out" && pwd)
rm -f "$out"/*.ready "$out/launch_fault.txt"
[[ -n $partition ]] || partition=stt-$(hostname -s 2>/dev/null || echo host)-$$
profile=$(cd "$(dirname "$profile")" && pwd)/$(basename "$profile")

# Belt and braces: the services load --profile explicitly; the factory default is the same file.
export FASTRTPS_DEFAULT_PROFILES_FILE=$profile

shm_before=$(mktemp)
shm_snapshot "$shm_before"

declare -A pid_of=()
start() {
  local name=$1; shift
  local priority=()
  (( rt_priority > 0 )) && priority=(--rt-priority "$(rt_priority_of "$name" "$rt_priority")")
  spawn "$out/$name.console.log" "$bin_dir/$name" --scenario "$scenario" --profile "$profile" \
    --domain "$domain" --partition "$partition" --out "$out" --timeout "$timeout" "${realtime[@]}" \
    "${priority[@]}" "${secure[@]}" "${wait_longer[@]}" "${extra[@]}" "$@"
  pid_of[$name]=$SPAWNED_PID
}

# Stops every process this script started (by PID) and removes the SHM files they left.
stop_all() {
  reap_all
  shm_cleanup
  rm -f "$shm_before"
}

interrupted=0
on_signal() { interrupted=1; }
trap on_signal INT TERM
# Ctrl-C reaches the whole process group: the stages may exit (with their own code) before this
# script's trap has run, so every place that sees a process gone checks `interrupted` first.
stop_interrupted() {
  echo "launch.sh: interrupted, stopping the stack" >&2
  stop_all
  exit "$EXIT_INTERRUPTED"
}

if [[ -n $record ]]; then
  [[ -x $bin_dir/stt-record ]] || { echo "launch.sh: $bin_dir/stt-record missing" >&2; stop_all; exit "$EXIT_CONFIG"; }
  spawn "$out/stt-record.console.log" "$bin_dir/stt-record" --out "$record" --profile "$profile" \
    --domain "$domain" --partition "$partition" --ready-file "$out/stt-record.ready" "${secure[@]}" ${STT_RECORD_ARGS:-}
  recorder=$SPAWNED_PID
  while [[ ! -f $out/stt-record.ready ]]; do
    kill -0 "$recorder" 2>/dev/null || { cat "$out/stt-record.console.log" >&2; stop_all; exit "$EXIT_CONFIG"; }
    sleep 0.05
  done
fi
# With a recorder every process counts it among the readers of its writers (--extra-readers 1):
# the volatile writers do not resend, and the recorder must not stand in for a stage.
for n in "${names[@]}"; do
  plant_args=()
  [[ $n == stt-diffdrive-sim ]] && read -r -a plant_args <<<"${STT_DIFFDRIVE_SIM_ARGS:-}"
  # The simulator and the diff-drive bridge read the tube; another plant need not.
  [[ $n == stt-tube-generator && ( $plant == none || ${#plant_cmd[@]} -gt 0 ) ]] && plant_args=(--tube-readers 1)
  start "$n" ${record:+--extra-readers 1} "${plant_args[@]}"
done
if (( ${#plant_cmd[@]} )); then
  # A foreign plant: started like a stage; it need not write a readiness file.
  spawn "$out/plant.console.log" "${plant_cmd[@]}" --scenario "$scenario" --profile "$profile" \
    --domain "$domain" --partition "$partition" --out "$out" "${realtime[@]}" "${secure[@]}"
  pid_of[plant]=$SPAWNED_PID
fi
echo "launch.sh: started ${names[*]} ${plant_cmd[*]} (pids ${SPAWNED_PIDS[*]}), plant $plant, domain $domain, partition $partition, profile $profile, out $out${secure[1]:+, DDS-Security from ${secure[1]}}"

# Wait until every process has matched its peers (each writes <out>/<name>.ready).
ready_deadline=$((SECONDS + 40))
while :; do
  (( interrupted )) && stop_interrupted
  missing=()
  for n in "${names[@]}"; do [[ -f $out/$n.ready ]] || missing+=("$n"); done
  (( ${#missing[@]} == 0 )) && break
  for n in "${names[@]}" ${plant_cmd[0]:+plant}; do
    if ! kill -0 "${pid_of[$n]}" 2>/dev/null; then
      wait "${pid_of[$n]}"; rc=$?
      (( interrupted )) && stop_interrupted
      echo "launch.sh: $n exited with $rc before the stack was ready (see $out/$n.console.log):" >&2
      tail -3 "$out/$n.console.log" >&2
      stop_all
      (( rc == EXIT_TASK_MET )) && rc=$EXIT_FAULT
      exit $rc
    fi
  done
  [[ -n $main ]] && (( SECONDS > ready_deadline )) && { echo "launch.sh: not ready: ${missing[*]}" >&2; stop_all; exit "$EXIT_FAULT"; }
  sleep 0.1
done
echo "launch.sh: all processes matched"

if [[ -z $main ]]; then
  # --plant none: the stages wait for an external plant; the run lasts until interrupted or
  # until a stage exits (the plant's run control ended the run, or a fault).
  echo "launch.sh: waiting for an external plant on domain $domain (Ctrl-C to stop)"
  while :; do
    (( interrupted )) && stop_interrupted
    for n in "${names[@]}"; do
      if ! kill -0 "${pid_of[$n]}" 2>/dev/null; then
        wait "${pid_of[$n]}"; rc=$?
        (( interrupted )) && stop_interrupted
        echo "launch.sh: $n exited with $rc; stopping the stack"
        stop_all
        exit $rc
      fi
    done
    sleep 0.2
  done
fi

# Run to the end: the plant decides. Progress every 10 s from the trace's last row.
plant_pid=${pid_of[$main]}
duration=$(sed -nE 's/^  duration:[[:space:]]*([0-9.eE+-]+).*/\1/p' "$scenario" | head -n 1)
started=$SECONDS
next_report=$((SECONDS + 10))
declare -A restarts_left=() gone=()
for n in stt-obstacle-tracker stt-tube-generator stt-controller; do restarts_left[$n]=$restarts; done
while kill -0 "$plant_pid" 2>/dev/null; do
  (( interrupted )) && stop_interrupted
  # A stage that died mid-run: restarted (realtime, --restart-stages), else left to the plant,
  # which faults in lockstep (no answer within --timeout) and brakes in realtime.
  for n in stt-obstacle-tracker stt-tube-generator stt-controller; do
    [[ -n ${gone[$n]:-} ]] || kill -0 "${pid_of[$n]}" 2>/dev/null && continue
    wait "${pid_of[$n]}"; rc=$?
    (( interrupted )) && stop_interrupted
    kill -0 "$plant_pid" 2>/dev/null || break
    if (( ${#realtime[@]} && rc != EXIT_TASK_MET && restarts_left[$n] > 0 )); then
      restarts_left[$n]=$((restarts_left[$n] - 1))
      rm -f "$out/$n.ready"
      for f in "$n.log" "$n.console.log"; do mv -f "$out/$f" "$out/${f%.log}.$SECONDS.log" 2>/dev/null; done
      start "$n"
      echo "launch.sh: $n died (exit $rc), restarted (pid ${pid_of[$n]})"
    else
      gone[$n]=$rc
      (( rc == EXIT_TASK_MET )) || echo "launch.sh: $n exited with $rc while the plant runs (see $out/$n.log)" >&2
    fi
  done
  if (( SECONDS >= next_report )); then
    t=$(tail -n 1 "$out/trace.csv" 2>/dev/null | cut -d, -f1)
    [[ $t =~ ^[0-9] ]] && printf 'launch.sh: t = %.1f s of at most %s s (%d s wall)\n' \
      "$t" "${duration:-?}" $((SECONDS - started))
    next_report=$((SECONDS + 10))
  fi
  sleep 0.1
done
wait "$plant_pid"; rc=$?
(( interrupted )) && stop_interrupted
if (( rc > 128 )); then
  reason="$main died by signal $((rc - 128)) at t = $(tail -n 1 "$out/trace.csv" 2>/dev/null | cut -d, -f1) s: no summary.json, trace.csv holds the steps written before"
  echo "$reason" > "$out/launch_fault.txt"
  echo "launch.sh: FAULT $reason" >&2
  rc=$EXIT_FAULT
fi
# The stages leave on the run-finished run control; give them a moment, then stop what is left.
deadline=$((SECONDS + 3))
for n in stt-world stt-obstacle-tracker stt-tube-generator stt-controller; do
  while kill -0 "${pid_of[$n]}" 2>/dev/null && (( SECONDS < deadline )); do sleep 0.1; done
done
if [[ -n $record ]]; then
  sleep 0.5  # the last samples in flight
  kill -INT "$recorder" 2>/dev/null
  while kill -0 "$recorder" 2>/dev/null && (( SECONDS < deadline + 15 )); do sleep 0.1; done
  tail -n 1 "$out/stt-record.console.log"
fi
stop_all
echo "launch.sh: $main exited with $rc ($( ((rc == EXIT_TASK_MET)) && echo "task met" || echo "see $out/$main.log"))"
exit $rc
