#!/usr/bin/env bash
# Runs every rotorforge benchmark and the comparisons against what a user would pick instead,
# and writes bench/RESULTS.md. One command, from anywhere:
#
#     bench/run.sh [BUILD_DIR]          (default BUILD_DIR: <repo>/build-bench)
#
# 1. configures BUILD_DIR in Release with the benchmarks on and builds only what it runs
#    (the benchmark programs, export_bench_inputs and the rotorforge tool);
# 2. runs each Google Benchmark program with --benchmark_repetitions (medians are reported);
# 3. runs the Python comparisons (Debian's python3 with numpy, scipy, cvxopt) on inputs the
#    C++ side exports, in the same run: plain-Python closed loop and numpy Monte Carlo batch
#    (both fly examples/paper-original.yaml, the paper's law, as bench_batch's
#    closed_loop_*/paper-original rows do), cvxopt on LMI (51);
# 4. times `rotorforge tune` of the built-in spec with --threads 1 and 2, and on 1 and 2 MPI
#    ranks of 1 thread each (bench/tune_mpi.sh);
# 5. measures the float header on an emulated Cortex-M4F (bench/target_cost.sh: instructions
#    per update() under QEMU, painted stack, code size);
# 6. times verification campaigns (bench/verify_campaign.sh: 1000 draws on 2 threads, the
#    per-core rate, 2000 draws on 1 and 2 MPI ranks);
# 7. writes bench/RESULTS.md (bench/write_results.py) with the machine, its load, medians,
#    ratios and every target marked met / not met.
# Environment: REPETITIONS (default 5), TUNE_REPETITIONS (default 1; 0 skips the tuning runs),
# VERIFY_REPETITIONS (default 3; 0 skips the campaigns),
# JOBS (build parallelism, default 2), PYTHON (default /usr/bin/python3).
# To judge a change to a hot path, build before and after in two folders and compare them
# with bench/ab_compare.py BUILD_A BUILD_B (alternating rounds, medians).
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${1:-$ROOT/build-bench}
OUT=$BUILD/bench-results
REPETITIONS=${REPETITIONS:-5}
TUNE_REPETITIONS=${TUNE_REPETITIONS:-1}
JOBS=${JOBS:-2}
PYTHON=${PYTHON:-/usr/bin/python3}

cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DROTORFORGE_BUILD_BENCH=ON >/dev/null
cmake --build "$BUILD" -j"$JOBS" --target rotorforge_benchmarks rotorforge
rm -rf "$OUT"
mkdir -p "$OUT"
uptime >"$OUT/load_before.txt"

for b in bench_controller bench_plant bench_simulation bench_batch bench_tuning bench_lmi; do
  exe="$BUILD/bench/$b"
  if [[ ! -x "$exe" ]]; then
    echo "run.sh: $b was not built (its layer is missing); its rows will say not measured" >&2
    continue
  fi
  echo "== $b" >&2
  # Repetitions of the benchmarks of a program are interleaved at random, so that a change of
  # the machine's load during the run spreads over all of them instead of biasing one.
  "$exe" --benchmark_repetitions="$REPETITIONS" --benchmark_enable_random_interleaving=true \
         --benchmark_report_aggregates_only=true \
         --benchmark_out="$OUT/$b.json" --benchmark_out_format=json
done

if [[ -x "$BUILD/bench/export_bench_inputs" ]]; then
  "$BUILD/bench/export_bench_inputs" "$OUT"
  echo "== Python comparisons" >&2
  "$PYTHON" "$ROOT/bench/compare/plain_python_sim.py" "$OUT/paper_case.json" "$OUT/plain_python.json"
  "$PYTHON" "$ROOT/bench/compare/numpy_batch_sim.py" "$OUT/paper_case.json" "$OUT/plain_python.json" \
            "$OUT/numpy_batch.json"
  "$PYTHON" "$ROOT/bench/compare/cvxopt_lmi.py" "$OUT/lmi_problems.json" "$OUT/cvxopt_lmi.json"
fi

# Wall time of the default tuning of the built-in spec, on 1 and on 2 threads; the tuner's
# CPU time (user + sys) is recorded with it: on a loaded machine it shows the work done.
if [[ "$TUNE_REPETITIONS" -gt 0 ]] && "$BUILD/design/cli/rotorforge" tune --help >/dev/null 2>&1; then
  for threads in 1 2; do
    for ((i = 0; i < TUNE_REPETITIONS; ++i)); do
      echo "== rotorforge tune --threads $threads (run $((i + 1)))" >&2
      TIMEFORMAT="$threads %R %U %S"
      if { time "$BUILD/design/cli/rotorforge" tune -o "$OUT/tune-$threads-$i" --threads "$threads" \
             --quiet 2>"$OUT/tune-$threads-$i.log"; } 2>"$OUT/tune-time.txt"; then
        cat "$OUT/tune-time.txt" >>"$OUT/tune_wall.txt"
      else
        echo "run.sh: rotorforge tune --threads $threads failed, see $OUT/tune-$threads-$i.log" >&2
      fi
    done
  done
fi

# The same tuning split over 1 and 2 MPI ranks, 1 thread each (bench/tune_mpi.sh; skipped
# without mpirun or MPI).
if [[ "$TUNE_REPETITIONS" -gt 0 ]]; then
  REPETITIONS=$TUNE_REPETITIONS bash "$ROOT/bench/tune_mpi.sh" "$BUILD" "$OUT"
fi

# The float header on an emulated Cortex-M4F: instructions, stack and code size per update()
# (bench/target_cost.sh; skipped with a message without qemu-system-arm or arm-none-eabi).
bash "$ROOT/bench/target_cost.sh" "$BUILD" "$OUT"

# Verification campaigns: 1000 draws on 2 threads, per-core rate, MPI 2 ranks against 1
# (bench/verify_campaign.sh; VERIFY_REPETITIONS, default 3, 0 skips).
if [ "${VERIFY_REPETITIONS:-3}" -gt 0 ]; then
  REPETITIONS=${VERIFY_REPETITIONS:-3} bash "$ROOT/bench/verify_campaign.sh" "$BUILD" "$OUT"
fi

uptime >"$OUT/load_after.txt"
"$PYTHON" "$ROOT/bench/write_results.py" "$OUT" "$BUILD" "$ROOT/bench/RESULTS.md"
echo "wrote $ROOT/bench/RESULTS.md" >&2
