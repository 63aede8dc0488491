#!/usr/bin/env bash
# stt-check and stt-sim on every broken fixture (exit 2, the key on stderr), on every shipped
# scenario (stt-check: 0 feasible, 1 infeasible with the failing condition; --bound sound|paper),
# and stt-sim's refusal of an infeasible design (exit 1) unless --allow-infeasible.
#   exit_codes.sh STT_CHECK STT_SIM SOURCE_DIR
source "$(dirname "${BASH_SOURCE[0]}")/../tool_test_lib.sh" "$@"

expect() {  # expect CODE KEY CMD...: exit code CODE and KEY on stderr
  local code=$1 key=$2; shift 2
  local rc=0
  "$@" >"$work/out" 2>"$work/err" || rc=$?
  (( rc == code )) || { fail "$* exited $rc, expected $code: $(head -c 400 "$work/err")"; return; }
  [[ -z $key ]] || grep -qF -- "$key" "$work/err" || fail "$* did not name '$key' on stderr: $(head -c 400 "$work/err")"
}

# Every fixture of tests/data/scenarios/README.md: | `file.yaml` | kind | `key` | ...
while IFS='|' read -r _ file _ key _; do
  file=$(echo "$file" | tr -d ' `')
  key=$(echo "$key" | tr -d ' `')
  [[ $file == *.yaml ]] || continue
  expect 2 "$key" "$check" "$src/tests/data/scenarios/$file"
  expect 2 "$key" "$sim" "$src/tests/data/scenarios/$file" --out "$work/run" --quiet
  count=$((${count:-0} + 1))
done < "$src/tests/data/scenarios/README.md"
(( ${count:-0} >= 20 )) || fail "only ${count:-0} fixtures found in the README table"
expect 2 "<file>" "$check" "$src/tests/data/scenarios/does_not_exist.yaml"

for s in mobile_robot_2d quadrotor_3d spacecraft_attitude comparison_input_constrained \
         comparison_rt_stt; do
  expect 0 "" "$check" "$src/deploy/scenarios/$s.yaml"
  grep -q "FEASIBLE: every condition holds" "$work/out" || fail "stt-check $s printed no verdict"
done
# The paper's gains, refused by the sound bound of Lemma 3 (docs/CERTIFICATE.md). The quadrotor's
# is certified by the paper's certificate (its statement of the lemma, --bound paper, in continuous
# time, --continuous-time), the spacecraft's by neither; sampled at dt even --bound paper refuses
# the quadrotor's (sampled_funnel).
expect 1 "condition tau_bar[0] fails: required 15.43" "$check" \
  "$src/deploy/scenarios/spacecraft_paper_gains.yaml"
grep -q "tau_bar\[2\] .* NO " "$work/out" || fail "stt-check table does not mark tau_bar[2] NO"
expect 1 "(sound bound, sampled time): condition tau_bar[0] fails: required 23.01" "$check" \
  "$src/deploy/scenarios/quadrotor_3d_paper_gains.yaml"
grep -qE "^verdict +INFEASIBLE +FEASIBLE" "$work/out" ||
  fail "stt-check does not print the sound and the paper's verdicts side by side"
grep -qE "^required tau\[2\] +25\.05.* +9\.41.* +10" "$work/out" ||
  fail "stt-check does not print the required tau of both bounds"
expect 0 "" "$check" --bound paper --continuous-time \
  "$src/deploy/scenarios/quadrotor_3d_paper_gains.yaml"
grep -q "this report uses: paper" "$work/out" || fail "stt-check --bound paper did not use it"
grep -q "this report uses: continuous time" "$work/out" || fail "--continuous-time not used"
expect 1 "(paper bound, sampled time): condition sampled_funnel[" "$check" --bound paper \
  "$src/deploy/scenarios/quadrotor_3d_paper_gains.yaml"
expect 1 "(paper bound, sampled time): condition tau_bar[0] fails: required 17.05" "$check" --bound paper \
  "$src/deploy/scenarios/spacecraft_paper_gains.yaml"
expect 2 "--bound" "$check" --bound loose "$src/deploy/scenarios/quadrotor_3d.yaml"

# stt-sim refuses the infeasible design, and runs it when told to (5 s of it).
expect 1 "refusing to run" "$sim" "$src/deploy/scenarios/spacecraft_paper_gains.yaml" \
  --out "$work/refused" --quiet
[[ ! -e $work/refused/summary.json ]] || fail "stt-sim wrote a summary for a refused design"
sed -E 's/^(  duration:).*/\1 5.0/' "$src/deploy/scenarios/spacecraft_paper_gains.yaml" > "$work/short.yaml"
rc=0
"$sim" "$work/short.yaml" --out "$work/allowed" --quiet --allow-infeasible >/dev/null 2>&1 || rc=$?
(( rc == 3 )) || fail "stt-sim --allow-infeasible exited $rc, expected 3 (ran, task not met in 5 s)"
grep -q '"feasible": false' "$work/allowed/summary.json" || fail "summary does not say feasible: false"

(( failures == 0 )) && echo "OK: exit codes and messages as specified"
exit $(( failures > 0 ))
