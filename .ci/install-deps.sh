#!/usr/bin/env bash
# Installs the Debian 12 packages the project builds, tests and runs with. Idempotent: installs
# only what is missing. Needs root (or sudo).
set -euo pipefail
packages=(cmake ninja-build g++ pkg-config libegl-dev libgl-dev libosmesa6-dev libglfw3-dev libglm-dev
  libopenimageio-dev openimageio-tools libopencv-core-dev libgtest-dev python3-glad glslang-tools
  libimgui-dev nlohmann-json3-dev xvfb xauth gnuplot-nox libcli11-dev
  clang-14 libclang-rt-14-dev)  # clang: the sanitizer build and the libFuzzer harnesses (tests/fuzz)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  echo "installing: ${missing[*]}"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
