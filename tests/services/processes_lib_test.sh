#!/usr/bin/env bash
# deploy/lib/processes.sh on its own (no DDS): the exit-code table, reap_all (SIGTERM, SIGKILL
# 5 s later, only the recorded PIDs) and shm_cleanup (only Fast DDS files created after
# shm_snapshot that no process has locked), with stand-in processes and files.
#   processes_lib_test.sh SOURCE_DIR
set -uo pipefail
src=${1:?source dir}
source "$src/deploy/lib/processes.sh"
work=$(mktemp -d /tmp/stt-processes-lib-test.XXXXXX)
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
others=()  # processes this test starts without spawn (reap_all must leave them alone)
files=()   # /dev/shm files this test creates
cleanup() {
  local pid
  for pid in "${others[@]}" ${obeys:-} ${ignores:-}; do
    kill -KILL "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
  done
  reap_all 2>/dev/null
  for f in "${files[@]}"; do rm -f "/dev/shm/$f"; done
  rm -rf "$work"
}
trap cleanup EXIT

# --- the exit-code table (stt-sim, stt-plant-sim, launch.sh) ----------------------------------
[[ "$EXIT_TASK_MET $EXIT_INFEASIBLE $EXIT_CONFIG $EXIT_TASK_NOT_MET $EXIT_FAULT $EXIT_INTERRUPTED" == \
   "0 1 2 3 4 130" ]] || fail "exit-code table changed"

# --- reap_all -----------------------------------------------------------------------------------
spawn "$work/obeys.log" sleep 300
obeys=$SPAWNED_PID
spawn "$work/ignores.log" bash -c 'trap "" TERM; while :; do sleep 0.1; done'
ignores=$SPAWNED_PID
sleep 300 &
others+=($!)
sleep 0.5  # let the second one install its trap
(( ${#SPAWNED_PIDS[@]} == 2 )) || fail "spawn recorded ${#SPAWNED_PIDS[@]} PIDs, expected 2"
started=$SECONDS
reap_all 2>"$work/reap.err"
elapsed=$((SECONDS - started))
kill -0 "$obeys" 2>/dev/null && fail "a process that obeys SIGTERM is still alive"
kill -0 "$ignores" 2>/dev/null && fail "a process that ignores SIGTERM is still alive"
(( elapsed >= 4 && elapsed <= 8 )) || fail "SIGKILL came after $elapsed s, expected about 5 s"
grep -q "pid $ignores did not stop within 5 s, killing" "$work/reap.err" ||
  fail "reap_all did not say it killed $ignores: $(cat "$work/reap.err")"
grep -q "pid $obeys" "$work/reap.err" && fail "reap_all reported $obeys, which obeyed SIGTERM"
kill -0 "${others[0]}" 2>/dev/null || fail "reap_all stopped a process it had not started"
(( ${#SPAWNED_PIDS[@]} == 0 )) || fail "reap_all left ${#SPAWNED_PIDS[@]} PIDs recorded"

# --- shm_cleanup ----------------------------------------------------------------------------------
tag=sttlibtest$$
make_pair() {  # make_pair NAME: a segment, its lock file and its semaphore, as Fast DDS does
  : >"/dev/shm/$1"; : >"/dev/shm/$1_el"; : >"/dev/shm/sem.$1_mutex"
  files+=("$1" "$1_el" "sem.$1_mutex")
}
make_pair "fastrtps_${tag}_old"  # there before the run
shm_snapshot "$work/shm_before"
make_pair "fastrtps_${tag}_free"  # created during the run, nobody holds it: removed
make_pair "fastrtps_${tag}_held"  # created during the run, locked by a live process: kept
# One process that holds the lock (flock(1) with a command would leave its child behind).
bash -c 'exec 9>"$1" && flock -x 9 && exec sleep 300' _ "/dev/shm/fastrtps_${tag}_held_el" &
others+=($!)
port=fastrtps_port99${$}99  # a port segment whose lock file went with its killed owner: removed
: >"/dev/shm/$port"; : >"/dev/shm/sem.${port}_mutex"
files+=("$port" "sem.${port}_mutex")
: >"/dev/shm/other_${tag}"  # not Fast DDS: kept
files+=("other_${tag}")
for _ in $(seq 50); do  # until flock holds the lock
  flock -n -x "/dev/shm/fastrtps_${tag}_held_el" true 2>/dev/null || break
  sleep 0.1
done
[[ -n $(shm_new_files | grep "${tag}_free") ]] || fail "shm_new_files does not list a new file"
[[ -z $(shm_new_files | grep "${tag}_old") ]] || fail "shm_new_files lists a file from before"
shm_cleanup
for f in "fastrtps_${tag}_free" "fastrtps_${tag}_free_el" "sem.fastrtps_${tag}_free_mutex" \
         "$port" "sem.${port}_mutex"; do
  [[ -e /dev/shm/$f ]] && fail "shm_cleanup left /dev/shm/$f"
done
for f in "fastrtps_${tag}_old" "fastrtps_${tag}_old_el" "sem.fastrtps_${tag}_old_mutex" \
         "fastrtps_${tag}_held" "fastrtps_${tag}_held_el" "sem.fastrtps_${tag}_held_mutex" \
         "other_${tag}"; do
  [[ -e /dev/shm/$f ]] || fail "shm_cleanup removed /dev/shm/$f"
done

(( failures == 0 )) && echo "OK: exit codes, reap_all and shm_cleanup as specified"
exit $(( failures > 0 ))
