#!/usr/bin/env bash
# Installs the Debian packages auger needs; skips those already installed. Idempotent.
# Usage: scripts/install-deps.sh [--minimal]   (--minimal: host build and tests only, no cross tools)
set -euo pipefail

core=(build-essential cmake pkg-config
      libeigen3-dev libboost-dev libsqlite3-dev sqlite3 zlib1g-dev
      doctest-dev libcli11-dev libtomlplusplus-dev nlohmann-json3-dev
      libomp-dev libopenmpi-dev openmpi-bin gnuplot-nox jq
      clang libclang-rt-14-dev liggghts chromium python3-can)
cross=(g++-aarch64-linux-gnu g++-arm-linux-gnueabihf gcc-arm-none-eabi libnewlib-arm-none-eabi
       libstdc++-arm-none-eabi-newlib qemu-user)

wanted=("${core[@]}")
[ "${1:-}" = "--minimal" ] || wanted+=("${cross[@]}")

missing=()
for pkg in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#wanted[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
