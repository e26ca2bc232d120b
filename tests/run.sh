#!/usr/bin/env bash
# Installs what is missing, builds with warnings as errors, runs the default test suite
# (everything but the "slow" label), then builds the CPU reference alone (-DSKY_BUILD_GL=OFF: it
# must not need the engine) and runs its tool. Usage: bash tests/run.sh [extra ctest args]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/.ci/install-deps.sh"
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSKY_WERROR=ON
cmake --build "$root/build" -j"$(nproc)"
(cd "$root/build" && ctest -LE slow --output-on-failure -j"$(nproc)" "$@")
cmake -S "$root" -B "$root/build-nogl" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSKY_WERROR=ON -DSKY_BUILD_GL=OFF
cmake --build "$root/build-nogl" -j"$(nproc)" --target sky-ref sky_model_tests
"$root/build-nogl/tests/model/sky_model_tests" --gtest_brief=1
"$root/build-nogl/luts/sky-ref" radiance --sun-zenith 30 --view-zenith 60 --view-azimuth 90 --orders 1 --quiet
