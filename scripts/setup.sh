#!/usr/bin/env bash
# Installs the Debian 12 packages isoemp needs (idempotent: apt runs only when something
# is missing), then configures and builds into build/.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config
  libeigen3-dev liburdfdom-dev libtinyxml2-dev nlohmann-json3-dev libcli11-dev libgtest-dev
  liborocos-kdl-dev libkdl-parser-dev libbullet-dev
  libosmesa6-dev libgl-dev libglfw3-dev libimgui-dev libassimp-dev libstb-dev python3-glad xvfb xauth
  gnuplot-nox parallel python3-yaml chromium
  pybind11-dev python3-dev python3-numpy python3-pytest help2man doxygen
  clang-14 libfuzzer-14-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  echo "setup: installing ${missing[*]}"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)"
