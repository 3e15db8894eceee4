#!/usr/bin/env bash
# Fuzzes the parsers that read user files: builds the libFuzzer targets of tests/fuzz in
# build-sanitize (the `sanitize` preset of CMakePresets.json: clang, ASan + UBSan + coverage;
# after scripts/sanitize.sh nothing is left to build), checks that every seed of
# tests/fuzz/corpus/<target>/ passes, then mutates from the seeds
# for FUZZ_SECONDS (default 60) per target. Exit status: non-zero on any crash, sanitizer
# report, escaped exception, leak, timeout or out-of-memory; the offending input is kept in
# build-sanitize/findings/<target>/ and printed as a base64 line to paste into a regression test.
#   FUZZ_SECONDS=300 scripts/fuzz.sh            # longer
#   FUZZ_TARGETS="spec_loader" scripts/fuzz.sh  # one target
#   FUZZ_SEED=1 scripts/fuzz.sh                 # reproducible mutation sequence
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${FUZZ_SECONDS:-60}
build=build-sanitize
jobs=${FUZZ_BUILD_JOBS:-$(nproc)}

cmake --preset sanitize >/dev/null
cmake --build --preset fuzz -j"$jobs"

targets=${FUZZ_TARGETS:-}
if [ -z "$targets" ]; then
  for exe in "$build"/tests/fuzz/fuzz_*; do
    [ -x "$exe" ] && targets="$targets ${exe##*/fuzz_}"
  done
fi
[ -n "$targets" ] || { echo "fuzz: no fuzz targets were built" >&2; exit 1; }

export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1:abort_on_error=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}

failed=0
summary=""
for t in $targets; do
  exe="$build/tests/fuzz/fuzz_$t"
  seeds="tests/fuzz/corpus/$t"
  work="$build/fuzz-corpus/$t"     # grows with the inputs that found new coverage
  findings="$build/findings/$t"
  log="$build/fuzz-$t.log"
  mkdir -p "$work" "$findings"
  dict=()
  [ -f "tests/fuzz/$t.dict" ] && dict=(-dict="tests/fuzz/$t.dict")
  seed=()
  [ -n "${FUZZ_SEED:-}" ] && seed=(-seed="$FUZZ_SEED")

  echo "fuzz: $t: seeds"
  if ! "$exe" -runs=0 "$seeds" >"$log" 2>&1; then
    echo "fuzz: $t: a seed of $seeds fails" >&2
    tail -n 60 "$log" >&2
    failed=1
    continue
  fi

  echo "fuzz: $t: ${seconds} s"
  rc=0
  # libFuzzer stops itself after -max_total_time; the outer timeout bounds a hung process.
  timeout --kill-after=30 $((seconds + 120)) \
    "$exe" "$work" "$seeds" "${dict[@]}" "${seed[@]}" \
      -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 -max_len=16384 \
      -print_final_stats=1 -artifact_prefix="$findings/" >"$log" 2>&1 || rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -n 1 || true)
  summary="$summary$(printf '%-12s %10s executions  %s  exit %d' "$t" "${execs:-?}" "${cov:-cov: ?}" "$rc")\n"
  if [ "$rc" -ne 0 ] || compgen -G "$findings/*" >/dev/null; then
    failed=1
    echo "fuzz: $t: FAILED (exit $rc); log $log" >&2
    grep -E -m 40 -A 30 'ERROR: |runtime error|==[0-9]+==|terminate called|uncaught' "$log" >&2 || tail -n 60 "$log" >&2
    for f in "$findings"/*; do
      [ -f "$f" ] || continue
      echo "fuzz: $t: input $f (base64): $(base64 -w0 "$f")" >&2
    done
  fi
done

printf "fuzz: results (libFuzzer final stats)\n%b" "$summary"
exit "$failed"
