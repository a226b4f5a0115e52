#!/usr/bin/env bash
# Installs cfplan's build dependencies from Debian packages (Debian 12) when any is missing.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev
  libboost-dev libboost-graph-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libompl-dev libfcl-dev libspdlog-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libassimp-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  clang libclang-rt-14-dev  # fuzzing (scripts/fuzz.sh): clang++ and its libFuzzer/sanitizer runtime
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
