#!/usr/bin/env bash
# The generated float header's cost on an emulated Cortex-M4F (QEMU mps2-an386), from the
# programs of the target test (tests/target):
#
#     bench/target_cost.sh [BUILD_DIR] [OUT_DIR]     (defaults: <repo>/build, BUILD_DIR/bench-results)
#
# * instructions per update(): every executed guest instruction counted by the QEMU plugin
#   bench/qemu_insn_count.c between the rf_mark() calls around each update() of the replay
#   (2000 steps of the recorded paper-I flight, 900 adversarial cases, 100 non-finite ones:
#   the fail-safe path), the cost of the brackets subtracted;
# * the deepest stack of each call, from the painted stack the replay program checks;
# * code size: update() alone, and everything it reaches (update_only.elf, linked with the
#   control step as entry point and unused sections dropped: update(), newlib's libm
#   functions it calls and what they call).
# * the same instruction count for the FaultTolerantController of the design with the
#   all-rotor observer (replay_ftc.elf), written to target_ftc.txt (no budget);
# Writes OUT_DIR/target_summary.json (the comparison's figures), target_compare.txt,
# target_symbols.txt (arm-none-eabi-nm -S of update_only.elf) and target_sections.txt;
# bench/write_results.py puts them into bench/RESULTS.md. Exits 0 without output files,
# saying why, when qemu-system-arm or the arm-none-eabi toolchain is missing.
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${1:-$ROOT/build}
OUT=${2:-$BUILD/bench-results}
JOBS=${JOBS:-2}
for tool in qemu-system-arm arm-none-eabi-g++ arm-none-eabi-nm arm-none-eabi-size; do
  if ! command -v "$tool" >/dev/null; then
    echo "target_cost.sh: $tool missing (scripts/setup.sh installs it); the target cost is not measured" >&2
    exit 0
  fi
done

targets=$(cmake --build "$BUILD" --target help)
if [[ $targets != *rotorforge_target_tests* ]]; then
  echo "target_cost.sh: $BUILD has no target test (ROTORFORGE_BUILD_TESTS off?); the target cost is not measured" >&2
  exit 0
fi
cmake --build "$BUILD" -j"$JOBS" --target rotorforge_target_tests
T=$BUILD/tests/target
FW=$T/firmware
mkdir -p "$OUT"

mark=$(arm-none-eabi-nm "$FW/replay.elf" | awk '$2 == "T" && $3 == "rf_mark" { print $1 }')
qemu-system-arm -M mps2-an386 -nographic -monitor none -serial none \
  -chardev file,id=semihosting,path="$OUT/target_output.txt" \
  -semihosting-config enable=on,target=native,chardev=semihosting \
  -plugin "$T/libqemu_insn_count.so,mark=0x$mark,out=$OUT/target_counts.txt" \
  -kernel "$FW/replay.elf"
"$T/compare_target" "$OUT/target_output.txt" --counts "$OUT/target_counts.txt" --budget \
  --summary "$OUT/target_summary.json" >"$OUT/target_compare.txt" 2>&1 || true
cat "$OUT/target_compare.txt" >&2

# The FaultTolerantController (the same design with the all-rotor observer block): the same
# replay through its update(), instructions only (its commands differ from the Controller's by
# design, so no comparison and no budget). Per call: the pair's difference minus the cheapest
# calibration pair, as compare_target counts them.
if [[ -f $FW/replay_ftc.elf ]]; then
  mark_ftc=$(arm-none-eabi-nm "$FW/replay_ftc.elf" | awk '$2 == "T" && $3 == "rf_mark" { print $1 }')
  qemu-system-arm -M mps2-an386 -nographic -monitor none -serial none \
    -chardev file,id=semihosting,path="$OUT/target_ftc_output.txt" \
    -semihosting-config enable=on,target=native,chardev=semihosting \
    -plugin "$T/libqemu_insn_count.so,mark=0x$mark_ftc,out=$OUT/target_ftc_counts.txt" \
    -kernel "$FW/replay_ftc.elf"
  awk 'NR <= 8 { c[NR] = $1; if (NR % 2 == 0) { d = c[NR] - c[NR - 1]; if (NR == 2 || d < o) o = d }; next }
       NR % 2 == 1 { a = $1; next }
       { n++; v = $1 - a - o; s += v; if (n <= 2000) { sf += v; nf++ }; if (v > m) m = v }
       END { printf "FaultTolerantController::update, float, emulated Cortex-M4F: mean %.0f instructions per call on the recorded flight (%d calls), mean %.0f over all %d cases, at most %d\n", sf / nf, nf, s / n, n, m }' \
    "$OUT/target_ftc_counts.txt" | tee "$OUT/target_ftc.txt" >&2
fi

arm-none-eabi-nm -S --size-sort -C "$FW/update_only.elf" >"$OUT/target_symbols.txt"
arm-none-eabi-size -A "$FW/update_only.elf" >"$OUT/target_sections.txt"
echo "target_cost.sh: wrote $OUT/target_summary.json" >&2
