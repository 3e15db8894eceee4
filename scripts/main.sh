#!/usr/bin/env bash
# The README's first command: set up, build, and run the main job on the built-in paper spec.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build=${ROTORFORGE_BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$(nproc)" --target rotorforge
out=${1:-out/paper}
"$build/design/cli/rotorforge" compare -o "$out"
echo "main: results in $out (compare.md, metrics.json, plots)"
