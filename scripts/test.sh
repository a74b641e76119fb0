#!/usr/bin/env bash
# Sets up the machine, builds rad and runs every test. Exits non-zero on any failure.
#   ./scripts/test.sh                     the whole suite (Release build in build/) but for the
#                                         longer experiment runs (label experiment)
#   ./scripts/test.sh --sanitize          the same under AddressSanitizer + UBSan (build-asan/),
#                                         but for the two wall-clock timing runs, the long
#                                         physics runs (label long) and three repeats (label
#                                         repeat), and with 120 random traces in the property
#                                         test instead of 1,000
#   ./scripts/test.sh --sanitize --subset under the sanitizers, only the controller, dialogue,
#                                         scenarios (without the runner), fuzz-corpus and CLI tests
set -euo pipefail
cd "$(dirname "$0")/.."

sanitize=0
subset=0
for arg in "$@"; do
  case "$arg" in
    --sanitize) sanitize=1 ;;
    --subset) subset=1 ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
    *) echo "test.sh: unknown option '$arg' (try --help)" >&2; exit 2 ;;
  esac
done
if [ "$subset" -eq 1 ] && [ "$sanitize" -eq 0 ]; then
  echo "test.sh: --subset goes with --sanitize" >&2
  exit 2
fi

./scripts/setup.sh
# Per-test limit [s]: the longest test, the random-trace property test, takes about 1 min (1,000
# traces) and about 1 min instrumented (120 traces) here.
timeout_s=600
[ "$sanitize" -eq 0 ] || timeout_s=1200
ctest_args=(--output-on-failure -j "$(nproc)" --timeout "$timeout_s")
if [ "$sanitize" -eq 1 ]; then
  export BUILD_DIR=build-asan
  # The instrumentation makes each random trace about 15 times slower; 120 of them still reach
  # every ending (the test checks it), and the normal suite runs 1,000.
  export RAD_PROPERTY_TRACES=${RAD_PROPERTY_TRACES:-120}
  # A leak at exit is a finding too; UBSan stops at the first report with a stack.
  export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
  # Leaks inside Mesa's OSMesa only (see the file); every other leak still fails the test.
  export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0}
  if [ "$subset" -eq 1 ]; then
    # Only the pure-logic tests and the command line: the simulation tests are the slow part.
    cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release -DRAD_SANITIZE=ON \
      -DRAD_BUILD_BENCHMARKS=OFF >/dev/null
    cmake --build build-asan -j "${RAD_BUILD_JOBS:-$(nproc)}" \
      --target rad controller_test dialogue_test scenarios_test fuzz_corpus_test
    # Test programs outside the subset are not built; CTest lists them as *_NOT_BUILT.
    for dir in controller scenarios fuzz cli; do
      ctest --test-dir "build-asan/tests/$dir" "${ctest_args[@]}" -E '_NOT_BUILT$'
    done
    exit 0
  fi
  ./scripts/build.sh -DRAD_SANITIZE=ON -DRAD_BUILD_BENCHMARKS=OFF
  # The two 10 s wall-clock runs (label realtime) measure timing, which the instrumentation
  # changes, and the long physics runs (label long: 20 tube dressings, 100 s of stepping, the
  # emergent sets' subset, the comfort and physical-release trials) repeat at length what shorter
  # instrumented tests cover; all of them run in the normal suite.
  # Label repeat: runs whose instrumented form only repeats code other instrumented tests cover
  # (byte-identical outputs across --jobs, rad diff of four runs, the study as a Slurm job array).
  ctest_args+=(-LE "realtime|long|repeat|experiment")
else
  ./scripts/build.sh
  # Label experiment: longer runs of what a shorter test checks (rad paper --emergent over all
  # 40 participants); `ctest --test-dir build -L experiment` runs them.
  ctest_args+=(-LE "experiment")
fi
cd "${BUILD_DIR:-build}"
ctest "${ctest_args[@]}"
