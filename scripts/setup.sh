#!/usr/bin/env bash
# Installs cfplan's build dependencies from Debian packages (Debian 12) when any is missing.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev
  libboost-dev libboost-graph-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libompl-dev libspdlog-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcgal-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  # Python bindings (apps/python/) and their pytest suite, for Debian's /usr/bin/python3
  python3 python3-dev pybind11-dev python3-numpy python3-pytest
  # the browser test of `cfplan view` (tests/viewer/): headless Chromium with SwiftShader WebGL
  chromium fonts-dejavu-core
  # fuzzing (scripts/fuzz.sh, tests/fuzz/): clang++ and its libFuzzer and sanitizer runtime
  clang libclang-rt-14-dev
  # OMPL's benchmark statistics script, which reads `cfplan bench plan --log` (tests/apps)
  ompl-demos
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
