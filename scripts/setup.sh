#!/usr/bin/env bash
# Set-up for a fresh Debian 12 machine (run as root): installs the Debian packages moto needs when
# missing, then configures and builds in ./build (Release). Idempotent: a second run only rebuilds.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake libeigen3-dev libboost-dev libboost-test-dev libtomlplusplus-dev
          libcli11-dev nlohmann-json3-dev libsimbody-dev libbenchmark-dev gnuplot-nox
          python3-dev python3-pybind11 python3-numpy python3-pytest python3-matplotlib)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The developer tools too: moto_adaptation_tuning carries the ship rules of docs/observer.md sec. 11.3..11.6,
# and its refusals are ctests (tool_adaptation_tuning_*; none of them runs a tuning variant).
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DMOTO_BUILD_TOOLS=ON
cmake --build build -j"$(nproc)"
