#!/usr/bin/env bash
# Builds every target with AddressSanitizer and UndefinedBehaviorSanitizer (the `sanitize`
# preset of CMakePresets.json: clang, build-sanitize, -O1 with line tables, assertions on;
# the same build holds the libFuzzer targets of scripts/fuzz.sh) and runs the whole
# ctest suite under them: halt on the first error, leak detection on. The rotorforge
# processes that the CLI tests start inherit the options, so they are checked too: every
# AddressSanitizer and LeakSanitizer report is also written to build-sanitize/sanitizer-logs/,
# so a report in a child process fails this script even when the test around it passed (the
# reports are printed); an UndefinedBehaviorSanitizer report (no recovery, ROTORFORGE_SANITIZE)
# ends the process with exit code 87, which no CLI contract test accepts.
# Exit status: non-zero on a build failure, a failing or timed-out test, or any report.
#   SANITIZE_TEST_TIMEOUT=1800 scripts/sanitize.sh   # per-test limit [s], default 1200
#   SANITIZE_TESTS=reliability scripts/sanitize.sh   # only tests matching a ctest -R regex
set -euo pipefail
cd "$(dirname "$0")/.."

build=build-sanitize
jobs=${SANITIZE_BUILD_JOBS:-$(nproc)}
test_jobs=${SANITIZE_TEST_JOBS:-$(nproc)}
timeout_s=${SANITIZE_TEST_TIMEOUT:-1200}
logs="$PWD/$build/sanitizer-logs"

cmake --preset sanitize >/dev/null
cmake --build --preset sanitize -j"$jobs"

rm -rf "$logs"
mkdir -p "$logs"
# Exit codes 86-88: distinct from the CLI's 0/1/2/3, so a report in a child never passes for
# a contract exit code. detect_leaks: LeakSanitizer at the exit of every process.
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=0:exitcode=86:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1:log_path=$logs/asan"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:exitcode=87"
export LSAN_OPTIONS="exitcode=88"

select=()
[ -n "${SANITIZE_TESTS:-}" ] && select=(-R "$SANITIZE_TESTS")
rc=0
ctest --test-dir "$build" --output-on-failure --no-tests=error -j"$test_jobs" --timeout "$timeout_s" "${select[@]}" || rc=$?

if compgen -G "$logs/*" >/dev/null; then
  echo "sanitize: sanitizer reports:" >&2
  for f in "$logs"/*; do
    echo "=== $f" >&2
    cat "$f" >&2
  done
  rc=1
fi
if [ "$rc" -eq 0 ]; then echo "sanitize: clean (every test passed, no sanitizer report)"; fi
exit "$rc"
