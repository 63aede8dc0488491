#!/usr/bin/env bash
# Ctrl-C on a terminal: SIGINT to launch.sh's whole process group mid-run stops every process of
# the stack, launch.sh exits EXIT_INTERRUPTED (130) after saying so, and no process and no new
# Fast DDS shared-memory file is left behind.
#   ctrl_c.sh DOMAIN
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
domain=${1:?domain id}
sed -E 's/^(  duration:).*/\1 120.0/' "$STT_SOURCE_DIR/deploy/scenarios/mobile_robot_2d.yaml" \
  > "$WORK/long.yaml"
# setsid gives the launcher its own process group, as a terminal's foreground job has. A
# background job of this (non-interactive) script starts with SIGINT ignored, which a bash
# script cannot trap; a terminal's foreground job has it at its default: restore that.
spawn "$WORK/launch.log" setsid env --default-signal=INT STT_BIN_DIR="$STT_BIN_DIR" \
  "$STT_SOURCE_DIR/deploy/launch.sh" "$WORK/long.yaml" --out "$WORK/run" --domain "$domain"
launcher=$SPAWNED_PID
wait_until 30 grep -q "all processes matched" "$WORK/launch.log" ||
  { cat "$WORK/launch.log"; fail "stack never matched"; }
# Mid-run: 2 s of sim time stepped.
wait_until 60 sample_t_at_least "$domain" /stt/plant_state 2.0 || fail "the run did not reach t = 2 s"
group=$(ps -o pgid= -p "$launcher" | tr -d ' ')
[[ -n $group ]] || fail "launcher already gone"
members=$(ps -o pid= -g "$group" | wc -l)
(( members >= 5 )) || fail "expected the launcher and 4 processes in group $group, found $members"
kill -INT -- "-$group"
rc=0; wait_pid "$launcher" 30 || rc=$?
(( rc == 124 )) && fail "launch.sh still running 30 s after Ctrl-C"
# bash reports 130 for a script killed by SIGINT too: the message shows launch.sh handled it.
(( rc == EXIT_INTERRUPTED )) || { cat "$WORK/launch.log" >&2; fail "launch.sh exited $rc ($(exit_name "$rc")) after Ctrl-C, expected $EXIT_INTERRUPTED"; }
grep -q "launch.sh: interrupted" "$WORK/launch.log" || { cat "$WORK/launch.log" >&2; fail "launch.sh did not handle the interrupt"; }
# The launcher reaps its processes before it exits; a process left would still be there after 5 s.
no_member() { [[ -z $(ps -o pid= -g "$group") ]]; }
wait_until 5 no_member || fail "processes left after Ctrl-C: $(ps -o pid=,cmd= -g "$group")"
new_shm=$(shm_new_files || true)
[[ -z $new_shm ]] || fail "shared-memory files left after Ctrl-C: $new_shm"
echo "OK: Ctrl-C stopped every process of group $group (launcher exit $rc), no /dev/shm files left"
