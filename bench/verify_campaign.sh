#!/usr/bin/env bash
# What a verification campaign costs (docs/verification.md): the built-in design's campaign
# (paper-I, 20 s at the 1 ms step, the default distributions and sensor noise) timed as a user
# runs it, with `rotorforge verify`:
#   1. 1000 draws on 2 threads: wall time;
#   2. 200 draws on 1 thread: vehicle-steps (RK4 step + controller update) per second of CPU;
#   3. 2000 draws (1 thread per rank) under mpirun with 1 and with 2 ranks: wall time and ratio
#      (skipped without mpirun or a build without MPI).
# Each is repeated REPETITIONS times (default 3); medians are reported. Writes
# OUT/verify_campaign.json (bench/write_results.py turns it into RESULTS.md's section).
#     bench/verify_campaign.sh BUILD_DIR OUT_DIR
set -euo pipefail
BUILD=$1
OUT=$2
REPETITIONS=${REPETITIONS:-3}
exe="$BUILD/design/cli/rotorforge"
mkdir -p "$OUT"
# shellcheck source=bench/timed_run.sh
. "$(dirname "${BASH_SOURCE[0]}")/timed_run.sh"

campaign=() single=() mpi1=() mpi2=()
uptime >"$OUT/verify_load_before.txt"
for i in $(seq "$REPETITIONS"); do
  campaign+=("$(timed "$exe" verify -q --draws 1000 --threads 2 -o "$work/c$i")")
  single+=("$(timed "$exe" verify -q --draws 200 --threads 1 -o "$work/s$i")")
done
have_mpi=0
if command -v mpirun >/dev/null && [ -f "$BUILD/CMakeCache.txt" ] && grep -q "^MPI_CXX_LIB_NAMES:STRING=.\+" "$BUILD/CMakeCache.txt" && ! grep -q "^ROTORFORGE_MPI:STRING=OFF" "$BUILD/CMakeCache.txt"; then
  have_mpi=1
  mpi=(mpirun --oversubscribe)
  if [ "$(id -u)" -eq 0 ]; then mpi+=(--allow-run-as-root); fi
  for i in $(seq "$REPETITIONS"); do
    mpi1+=("$(timed "${mpi[@]}" -np 1 "$exe" verify -q --draws 2000 --threads 1 -o "$work/m1-$i")")
    mpi2+=("$(timed "${mpi[@]}" -np 2 "$exe" verify -q --draws 2000 --threads 1 -o "$work/m2-$i")")
    cmp -s "$work/m1-$i/draws.csv" "$work/m2-$i/draws.csv" || { echo "verify_campaign.sh: 1 and 2 ranks differ" >&2; exit 1; }
  done
fi
uptime >"$OUT/verify_load_after.txt"
steps=20000  # paper-I: 20 s at the 1 ms step (one controller update per step)
python3 - "$OUT/verify_campaign.json" "$have_mpi" "$steps" "${campaign[*]}" "${single[*]}" "${mpi1[*]}" "${mpi2[*]}" \
  "$(cat "$OUT/verify_load_before.txt")" "$(cat "$OUT/verify_load_after.txt")" <<'PY'
import json, sys
out, have_mpi, steps = sys.argv[1], sys.argv[2] == "1", int(sys.argv[3])
def pairs(s):
    v = [float(x) for x in s.split()]
    return [{"wall_s": v[i], "cpu_s": v[i + 1]} for i in range(0, len(v), 2)]
json.dump({"steps_per_draw": steps,
           "campaign_1000_threads_2": pairs(sys.argv[4]),
           "campaign_200_threads_1": pairs(sys.argv[5]),
           "mpi": have_mpi,
           "mpi_2000_ranks_1": pairs(sys.argv[6]) if have_mpi else [],
           "mpi_2000_ranks_2": pairs(sys.argv[7]) if have_mpi else [],
           "load_before": sys.argv[8].strip(), "load_after": sys.argv[9].strip()},
          open(out, "w"), indent=2)
PY
echo "wrote $OUT/verify_campaign.json" >&2
