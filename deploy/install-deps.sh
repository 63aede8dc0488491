#!/usr/bin/env bash
# Installs every Debian package the build, the tools and the tests need.
# Only Debian's archive is used; nothing is fetched from anywhere else.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config git clang-format clang libfuzzer-14-dev
  libeigen3-dev libbullet-dev libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev nlohmann-json3-dev
  libnlopt-cxx-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libsqlite3-dev
  python3 python3-matplotlib python3-numpy
  iproute2 tcpdump procps
  rt-tests  # cyclictest: the machine baseline of deploy/bench_latency.sh
  tshark
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if (( ${#missing[@]} )); then
  sudo_cmd=()
  (( EUID != 0 )) && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
