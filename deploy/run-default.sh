#!/usr/bin/env bash
# The main job on a fresh Debian machine: install the Debian packages, build, check the default
# scenario's feasibility, run it through the full distributed stack (four Fast DDS processes on
# loopback, lockstep) and plot the result.
#
#   deploy/run-default.sh [SCENARIO] [OUT_DIR] [LAUNCH OPTIONS]
#     defaults: the paper's 2-D case study, out/<scenario>; LAUNCH OPTIONS go to deploy/launch.sh,
#     e.g. `deploy/run-default.sh --record out/bag` also records the run as a ROS 2 bag.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
scenario=$root/deploy/scenarios/mobile_robot_2d.yaml
out=""
if (( $# > 0 )) && [[ $1 != --* ]]; then scenario=$1; shift; fi
if (( $# > 0 )) && [[ $1 != --* ]]; then out=$1; shift; fi
out=${out:-$root/out/$(basename "$scenario" .yaml)}
launch_options=("$@")

"$root/deploy/install-deps.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release -DSTT_BUILD_TESTS=OFF \
  -DSTT_BUILD_BENCHMARKS=OFF
cmake --build "$root/build" -j"$(nproc)"

echo "== offline feasibility check (stt-check)"
"$root/build/bin/stt-check" "$scenario"
echo "== full stack (deploy/launch.sh): $scenario -> $out"
rc=0
STT_BIN_DIR=$root/build/bin "$root/deploy/launch.sh" "$scenario" --out "$out" "${launch_options[@]}" ||
  rc=$?
if [[ -f $out/summary.json ]]; then
  cat "$out/summary.json"
  /usr/bin/python3 "$root/deploy/plot_run.py" "$out" --out "$out/run.png" &&
    echo "plot: $out/run.png"
fi
exit $rc
