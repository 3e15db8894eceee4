#!/usr/bin/env bash
# What splitting a tuning over MPI ranks buys (docs/tuning.md): `rotorforge tune` of the
# built-in spec, 1 thread per rank, under `mpirun -np 1` and `mpirun -np 2`: wall time, CPU
# time (user + sys of all ranks) and the ratio, each repeated REPETITIONS times (default 1:
# a default tuning takes a minute or two); the two runs' gains.json must agree byte for byte
# (but for the wall time). BUDGET (default: the spec's tuning.budget) shortens the runs, to
# check the script itself. Writes OUT/tune_mpi.json (bench/write_results.py puts the ratio in
# RESULTS.md's targets). Skipped, with mpi: false, without mpirun or in a build without MPI.
#     bench/tune_mpi.sh BUILD_DIR OUT_DIR
set -euo pipefail
BUILD=$1
OUT=$2
REPETITIONS=${REPETITIONS:-1}
BUDGET=${BUDGET:-}
exe="$BUILD/design/cli/rotorforge"
mkdir -p "$OUT"
# shellcheck source=bench/timed_run.sh
. "$(dirname "${BASH_SOURCE[0]}")/timed_run.sh"

args=(tune -q --threads 1)
if [ -n "$BUDGET" ]; then args+=(--budget "$BUDGET"); fi
r1=() r2=()
have_mpi=0
uptime >"$OUT/tune_mpi_load_before.txt"
if command -v mpirun >/dev/null && [ -f "$BUILD/CMakeCache.txt" ] && grep -q "^MPI_CXX_LIB_NAMES:STRING=.\+" "$BUILD/CMakeCache.txt" && ! grep -q "^ROTORFORGE_MPI:STRING=OFF" "$BUILD/CMakeCache.txt"; then
  have_mpi=1
  mpi=(mpirun --oversubscribe)
  if [ "$(id -u)" -eq 0 ]; then mpi+=(--allow-run-as-root); fi
  for i in $(seq "$REPETITIONS"); do
    r1+=("$(timed "${mpi[@]}" -np 1 "$exe" "${args[@]}" -o "$work/m1-$i")")
    r2+=("$(timed "${mpi[@]}" -np 2 "$exe" "${args[@]}" -o "$work/m2-$i")")
    cmp -s <(grep -v '"wall_time_s":' "$work/m1-$i/gains.json") <(grep -v '"wall_time_s":' "$work/m2-$i/gains.json") ||
      { echo "tune_mpi.sh: the gains of 1 and 2 ranks differ" >&2; exit 1; }
  done
fi
uptime >"$OUT/tune_mpi_load_after.txt"
python3 - "$OUT/tune_mpi.json" "$have_mpi" "${BUDGET:-spec}" "${r1[*]}" "${r2[*]}" \
  "$(cat "$OUT/tune_mpi_load_before.txt")" "$(cat "$OUT/tune_mpi_load_after.txt")" <<'PY'
import json, sys
out, have_mpi, budget = sys.argv[1], sys.argv[2] == "1", sys.argv[3]
def pairs(s):
    v = [float(x) for x in s.split()]
    return [{"wall_s": v[i], "cpu_s": v[i + 1]} for i in range(0, len(v), 2)]
json.dump({"mpi": have_mpi, "budget": budget,
           "ranks_1": pairs(sys.argv[4]) if have_mpi else [],
           "ranks_2": pairs(sys.argv[5]) if have_mpi else [],
           "load_before": sys.argv[6].strip(), "load_after": sys.argv[7].strip()},
          open(out, "w"), indent=2)
PY
echo "wrote $OUT/tune_mpi.json" >&2
