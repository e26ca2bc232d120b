#!/usr/bin/env bash
# The sanitizer build and its tests (tests/run.sh's sanitizer step). Usage: run_sanitized.sh ROOT
# clang-14, -fsanitize=address,undefined,float-cast-overflow, no recovery (the first report fails
# the test), GL-free (-DSKY_BUILD_GL=OFF keeps the build small on CI's two cores): the model
# (scene and atmosphere readers, output files), the CPU reference, sky-ref and its flags, and the
# fuzz harnesses (tests/fuzz). Runs the model unit tests, the fuzz corpora, sky-ref's CLI tests
# and the reference unit tests that take under 10 s each unsanitized (the longer solver and
# Monte Carlo validations take 10-300 s each under ASan and are left to the normal build).
# Prints the time each part took.
set -euo pipefail
root="$1"
san="${SKY_ASAN_DIR:-$root/build-asan}"
t0=$SECONDS
mkdir -p "$san"
CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$san" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1" \
  -DSKY_BUILD_GL=OFF -DSKY_WERROR=OFF -DSKY_SANITIZE=ON -DSKY_FUZZ=ON > "$san/configure.log"
cmake --build "$san" -j"$(nproc)" --target sky_model_tests sky_ref_tests sky-ref fuzz_scene fuzz_atmosphere fuzz_flags
t1=$SECONDS
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# Mesa's own leaks only: nothing here loads Mesa, but the same options serve a sanitized GL build
# run by hand (docs/robustness.md, "Sanitizers"; with LD_PRELOAD of the DRI driver there).
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/mesa.lsan.supp"
# The reference unit tests that take 9-320 s each under ASan (measured 2026-12-18 on 2 shared
# cores; 1135 s of the 1165 s the whole reference label takes sanitized), and the strategy
# validations that took 18-140 s each in CI's sanitizer step (240 s of test time within its 187 s at -j2):
# left to the normal build.
slow='^(OrdersVsPathTrace\.EarthNoonishOrdersOneAndTwo|MultipleScatteringBake\.ZenithSunGivesAnAxiallySymmetricField'
slow+='|ScatteringOrders\.(ConservativeAtmosphereOverBlackGroundConservesEnergy|HigherOrdersAddPositiveRadianceAndConverge'
slow+='|DeterministicAcrossThreadCounts|PhaseIntegralIsNormalisedAtEveryNode)|PathTracer\.(OrderOneMatchesSingleScatteringQuadrature'
slow+='|StopsAtTargetRelativeError|MajorantsHoldOnPresetsAndWrongOnesFailLoudly)|DeltaTracking\..*|SlabPathTracer\.'
slow+='(InfiniteMediumFurnaceAndEventCount|VanDeHulstTablesAsInDisort)|CloudNoise\.FullSizeBakeRanges|CloudAlbedo/.*'
slow+='|Strategies\.UnbiasedStrategiesMatchTheTruthOnEveryScene|StrategyFreeFlight\.WeightedEventDensityIsTransmittanceTimesSigma'
slow+='|PhotonMap\.(ErrorFallsWithTheRadius|ProgressiveRadiusDrivesTheErrorDown)|reference\.cache_fill)$'
(cd "$san" && ctest -L 'model|fuzz|reference' -LE slow -E "$slow" --output-on-failure -j"$(nproc)")
t2=$SECONDS
echo "sanitizer step: build $((t1 - t0)) s, tests $((t2 - t1)) s"
