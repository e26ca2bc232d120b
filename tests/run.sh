#!/usr/bin/env bash
# Installs what is missing, builds with warnings as errors, runs the default test suite
# (everything but the "slow" label); then a GL-free sanitizer build (-DSKY_BUILD_GL=OFF: the model,
# the CPU reference and sky-ref must build and run without the engine, and this build is the proof)
# runs the model, fuzz corpus, sky-ref CLI and reference unit tests under ASan + UBSan, and each
# fuzz harness fuzzes for a minute.
# Usage: bash tests/run.sh [extra ctest args]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/.ci/install-deps.sh"
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSKY_WERROR=ON
cmake --build "$root/build" -j"$(nproc)"
(cd "$root/build" && ctest -LE slow --output-on-failure -j"$(nproc)" "$@")

# Step: sanitizers. clang-14 with -fsanitize=address,undefined,float-cast-overflow (CMake option
# SKY_SANITIZE; SKY_FUZZ adds the libFuzzer harnesses), GL-free: the model unit tests, the fuzz
# corpora, sky-ref's CLI tests and the reference unit tests (tests/sanitizers/run_sanitized.sh says
# which). Mesa's own reports are suppressed by tests/sanitizers/mesa.lsan.supp alone.
bash "$root/tests/sanitizers/run_sanitized.sh" "$root"

# Step: fuzzing. Each harness of tests/fuzz fuzzes for SKY_FUZZ_SECONDS (default 60) from its
# corpus (tests/fuzz/corpus/<harness>, with the seeds of demo/scenes and luts/atmospheres); a
# finding fails the run and leaves its input in build-asan/fuzz-artifacts (add it to the corpus).
bash "$root/tests/fuzz/run_fuzz.sh" "$root" "${SKY_FUZZ_SECONDS:-60}"
