#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job: the default scene rendered offscreen
# (EGL) to out/sky.exr (physical float) and out/sky.png (tone-mapped), with per-pass times.
# With a display ($DISPLAY set) and --interactive it opens sky-demo instead.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/.ci/install-deps.sh"
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$root/build" -j"$(nproc)" --target sky-render sky-demo sky-ref
if [ "${1:-}" = "--interactive" ] && [ -n "${DISPLAY:-}" ]; then
  exec "$root/build/demo/sky-demo" --scene "$root/demo/scenes/default.json"
fi
mkdir -p "$root/out"
"$root/build/demo/sky-render" --scene "$root/demo/scenes/default.json" \
  --out "$root/out/sky.exr" --out "$root/out/sky.png" --stats "$root/out/sky-stats.json"
