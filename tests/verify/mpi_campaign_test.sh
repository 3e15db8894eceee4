#!/usr/bin/env bash
# A campaign under `mpirun -np R` for R = 1, 2, 3 (and threads 1 and 2) writes draws.csv and
# summary.json with the same bytes as one process without a launcher.
# Usage: mpi_campaign_test.sh ROTORFORGE MPIEXEC SOURCE_DIR
set -euo pipefail
exe=$1 mpiexec=$2 src=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The built-in spec cut to 2 s flights, 7 draws (not a multiple of 2 or 3: uneven blocks).
sed -e 's/^  duration: 20.0/  duration: 2.0/' -e 's/^  window: \[5.0, 20.0\]/  window: [1.0, 2.0]/' \
    "$src/examples/paper.yaml" > "$work/c.yaml"
cat >> "$work/c.yaml" <<'YAML'

verification:
  draws: 7
  seed: 3
  scenarios: [paper-I, paper-III]
  parameters:
    wind_speed: {distribution: uniform, min: 0.0, max: 2.0}
    gust_intensity: {distribution: fixed, value: 0.3}
YAML
# Open MPI as root needs --allow-run-as-root; --oversubscribe lets 3 ranks share 2 cores.
mpi=("$mpiexec" --oversubscribe)
if [ "$(id -u)" -eq 0 ]; then mpi+=(--allow-run-as-root); fi
"$exe" verify -q "$work/c.yaml" -o "$work/plain" --threads 1
status=0
for ranks in 1 2 3; do
  for threads in 1 2; do
    out="$work/r${ranks}t${threads}"
    "${mpi[@]}" -np "$ranks" "$exe" verify -q "$work/c.yaml" -o "$out" --threads "$threads"
    for f in draws.csv summary.json; do
      if ! cmp -s "$work/plain/$f" "$out/$f"; then
        echo "FAIL: $f differs with $ranks ranks x $threads threads"
        diff "$work/plain/$f" "$out/$f" | head -5 || true
        status=1
      fi
    done
  done
done
[ "$(wc -l < "$work/plain/draws.csv")" -eq 8 ] || { echo "FAIL: draws.csv has not 7 rows"; status=1; }
if [ $status -eq 0 ]; then echo "1 passed, 0 failed"; fi
exit $status
