#!/usr/bin/env bash
# `rotorforge tune` under `mpirun -np R` for R = 1, 2, 3 writes the same files as one process
# without a launcher, with the same bytes (gains.json but for its wall_time_s line, which
# times the run), and nothing else into the output folder; `design` under 2 ranks, which
# tunes the spec's law alone here (tuning.compare_laws: false), writes the same gains.json,
# history.csv and convergence.png as that one-process `tune`.
# Usage: mpi_tune_test.sh ROTORFORGE MPIEXEC SOURCE_DIR PRINT_SHORT_SPEC
set -euo pipefail
exe=$1 mpiexec=$2 src=$3 print_spec=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mpi=(bash "$src/tests/verify/mpirun.sh" "$mpiexec")
# The short tuning spec of tests/tuning/short_spec.hpp (printed by print_short_spec): 3 s
# scenarios, of which the two tuned ones make one point's 2 runs leave a rank empty at R = 3,
# and Ipopt's gradient batches split unevenly; here with a budget of 10 (a global CRS2 stage
# of 5 evaluations, then BOBYQA), no Monte Carlo draws and the spec's law alone.
# (design's verification flies every built-in scenario too: its one run is most of the time.)
"$print_spec" "monte_carlo: 0" "budget: 10" "global_fraction: 0.5" "compare_laws: false" \
  >"$work/short.yaml"
# gains.json without the line of the run's wall time.
untimed() { grep -v '"wall_time_s":' "$1"; }
status=0
same() {  # same FILE PLAIN_DIR OTHER_DIR LABEL
  local a="$2/$1" b="$3/$1"
  if [ "$1" = gains.json ]; then
    if ! cmp -s <(untimed "$a") <(untimed "$b"); then
      echo "FAIL: $1 differs ($4)"; diff <(untimed "$a") <(untimed "$b") | head -5 || true; status=1
    fi
  elif ! cmp -s "$a" "$b"; then
    echo "FAIL: $1 differs ($4)"; status=1
  fi
}
"$exe" tune -q "$work/short.yaml" -o "$work/plain" --seed 5
for ranks in 1 2 3; do
  out="$work/r$ranks"
  "${mpi[@]}" "$ranks" "$exe" tune -q "$work/short.yaml" -o "$out" --seed 5
  if [ "$(ls -A "$work/plain")" != "$(ls -A "$out")" ]; then
    echo "FAIL: other files with $ranks ranks: $(ls -A "$out" | tr '\n' ' ')"; status=1
  fi
  for f in $(ls -A "$work/plain"); do same "$f" "$work/plain" "$out" "$ranks ranks"; done
done
grep -q '"ran": true' "$work/plain/gains.json" || { echo "FAIL: Ipopt did not run"; status=1; }
# design: the ranks tune, the first rank alone goes on (generation, verification, report).
"${mpi[@]}" 2 "$exe" design -q "$work/short.yaml" -o "$work/d2" --seed 5 --allow-unflyable
[ -f "$work/d2/design.json" ] && [ -f "$work/d2/report.md" ] || { echo "FAIL: design under 2 ranks wrote no design"; status=1; }
for f in $(ls -A "$work/plain"); do same "$f" "$work/plain" "$work/d2" "design, 2 ranks"; done
# Ranks that do not run in lockstep (here: other seeds, by mpirun's MPMD form) are stopped
# with a message, and the first rank's output folder is left as it was (not created).
set +e
"${mpi[@]}" 1 "$exe" tune -q "$work/short.yaml" -o "$work/apart" --seed 5 : -np 1 "$exe" tune -q "$work/short.yaml" \
  -o "$work/apart" --seed 6 >"$work/apart.log" 2>&1
code=$?
set -e
if [ $code -eq 0 ] || ! grep -q "lost lockstep" "$work/apart.log" || [ -e "$work/apart" ]; then
  echo "FAIL: ranks out of lockstep: exit $code, output left: $(ls -A "$work/apart" 2>/dev/null | tr '\n' ' ')"
  head -5 "$work/apart.log"; status=1
fi
if [ $status -eq 0 ]; then echo "1 passed, 0 failed"; fi
exit $status
