#!/usr/bin/env bash
# The README's first command: set up, build, design the paper's controller from the built-in
# spec (LMI, tuning, design.json, header, verification, report), then install rotorforge and
# build and fly the sil_flight example on a header generated at its build time from that design.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build=${ROTORFORGE_BUILD_DIR:-build}
out=${1:-out/paper}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$(nproc)" --target rotorforge
"$build/design/cli/rotorforge" design -o "$out"
echo "main: the design is in $out (report.md, design.json, the header, plots)"

prefix="$PWD/out/install"
cmake --build "$build" -j"$(nproc)"
cmake --install "$build" --prefix "$prefix" >/dev/null
# The example flies the header generated from the design just made (its tuned gains).
cmake -S examples/sil_flight -B out/sil_flight -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  -DSIL_DESIGN="$(realpath "$out")/design.json" >/dev/null
cmake --build out/sil_flight -j"$(nproc)"
./out/sil_flight/sil_flight
