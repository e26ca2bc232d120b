#!/usr/bin/env bash
# Installs what is missing, builds with warnings as errors, and runs the default test suite
# (everything but the "slow" label). Usage: bash tests/run.sh [extra ctest args]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/.ci/install-deps.sh"
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSKY_WERROR=ON
cmake --build "$root/build" -j"$(nproc)"
cd "$root/build"
ctest -LE slow --output-on-failure -j"$(nproc)" "$@"
