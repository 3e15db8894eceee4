#!/usr/bin/env bash
# Builds rotorforge and runs the whole test suite (the README's second command).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${ROTORFORGE_BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$(nproc)"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)"
