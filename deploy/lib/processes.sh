# Process and Fast DDS shared-memory housekeeping shared by deploy/launch.sh and the stack tests
# (tests/services/lib.sh); sourced, bash only. Every process is started through `spawn`, which
# records its PID; `reap_all` stops exactly those PIDs (never by name), SIGTERM first and SIGKILL
# for what is still alive 5 s later; `shm_cleanup` removes the Fast DDS shared-memory files that
# appeared in /dev/shm after `shm_snapshot` and that no live process holds any more (a killed
# participant leaves its segments and lock files behind).

# --- exit codes of every tool (common/exit_codes/include/stt/exit_codes.hpp, the one table; --
# tests/common/exit_codes checks these names and values against it) --------------------------
EXIT_TASK_MET=0        # the run met the task (every tool: success)
EXIT_INFEASIBLE=1      # infeasible design refused (stt-check: design infeasible)
EXIT_CONFIG=2          # malformed scenario, options or DDS profile
EXIT_TASK_NOT_MET=3    # the run finished without meeting the task (stt-replay: runs differ)
EXIT_FAULT=4           # stage timeout, DDS error, I/O error, stopped by a signal
EXIT_BAD_BAG=5         # stt-bag, stt-replay: the bag cannot be read
EXIT_INTERRUPTED=130   # deploy/launch.sh stopped by SIGINT/SIGTERM (128 + SIGINT)

# --- SCHED_FIFO priorities of a realtime stack (launch.sh --rt-priority P) --------------------
# rt_priority_of NAME P: the priority of process NAME in a stack whose base priority is P. The
# sense-to-act loop (the plant: simulator, diff-drive bridge and robot; the controller) runs one
# above the tube chain (world, tracker, tube generator), so that a state's arrival at the
# controller preempts the stages it reaches at the same time (docs/BENCHMARKS.md).
rt_priority_of() {
  case $1 in
    stt-controller|stt-plant-sim|stt-diffdrive-bridge|stt-diffdrive-sim) echo $(( $2 + 1 )) ;;
    *) echo "$2" ;;
  esac
}

# What reap_all prints before a SIGKILL ("<prefix>: pid N did not stop within 5 s, killing").
PROCESSES_LOG_PREFIX=${PROCESSES_LOG_PREFIX:-processes}
SPAWNED_PIDS=()

# spawn LOGFILE CMD... : starts CMD in the background, stdout and stderr into LOGFILE, records
# its PID in SPAWNED_PIDS and sets SPAWNED_PID.
spawn() {
  local log=$1
  shift
  "$@" >"$log" 2>&1 &
  SPAWNED_PID=$!
  SPAWNED_PIDS+=("$SPAWNED_PID")
}

# reap_all: SIGTERM to every recorded PID, up to 5 s for all of them to exit, SIGKILL to the
# rest; waits for each (no zombie left) and empties the record.
reap_all() {
  local pid deadline
  for pid in "${SPAWNED_PIDS[@]}"; do kill -TERM "$pid" 2>/dev/null; done
  deadline=$((SECONDS + 5))
  for pid in "${SPAWNED_PIDS[@]}"; do
    while kill -0 "$pid" 2>/dev/null && ((SECONDS < deadline)); do sleep 0.1; done
    if kill -0 "$pid" 2>/dev/null; then
      echo "$PROCESSES_LOG_PREFIX: pid $pid did not stop within 5 s, killing" >&2
      kill -KILL "$pid" 2>/dev/null
    fi
    wait "$pid" 2>/dev/null
  done
  SPAWNED_PIDS=()
}

# shm_snapshot FILE: records which files /dev/shm holds now (FILE keeps the list).
shm_snapshot() {
  SHM_BEFORE=$1
  ls /dev/shm 2>/dev/null | sort >"$SHM_BEFORE"
}

# shm_new_files: the Fast DDS files of /dev/shm that were not there at shm_snapshot.
shm_new_files() {
  ls /dev/shm 2>/dev/null | sort | comm -13 "$SHM_BEFORE" - | grep fastrtps
}

# shm_unowned_files: the Fast DDS files created since shm_snapshot that no live process holds
# (what shm_cleanup removes; after a clean-up, a non-empty list means leftovers): a lock file
# (fastrtps_*_el / _sl) nobody has locked, with its segment and semaphore; a port segment whose
# lock file is gone (its owner was killed), with its semaphore.
_shm_existing() { local x; for x; do [[ -e /dev/shm/$x ]] && echo "$x"; done; return 0; }
shm_unowned_files() {
  local f
  while read -r f; do
    case $f in
      "") ;;
      fastrtps_*_el | fastrtps_*_sl)
        [[ -e /dev/shm/$f ]] || continue
        if flock -n -x "/dev/shm/$f" true 2>/dev/null; then
          _shm_existing "$f" "${f%_??}" "sem.${f%_??}_mutex"
        fi
        ;;
      fastrtps_port[0-9]*)
        [[ $f == *_el || $f == *_sl ]] && continue
        [[ -e /dev/shm/${f}_el || -e /dev/shm/${f}_sl ]] && continue
        _shm_existing "$f" "sem.${f}_mutex"
        ;;
    esac
  done <<<"$(ls /dev/shm 2>/dev/null | sort | comm -13 "$SHM_BEFORE" -)"
}

# shm_cleanup: removes the files shm_unowned_files lists. (Command substitutions, not process
# substitutions: bash waits for those, so no zombie outlives a script that exits right after.)
shm_cleanup() {
  local f
  while read -r f; do [[ -n $f ]] && rm -f "/dev/shm/$f"; done <<<"$(shm_unowned_files)"
}
