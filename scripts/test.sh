#!/usr/bin/env bash
# Sets up the machine, builds rad and runs every test. Exits non-zero on any failure.
#   ./scripts/test.sh              the whole suite (Release build in build/)
#   ./scripts/test.sh --sanitize   the same under AddressSanitizer + UBSan (build-asan/)
set -euo pipefail
cd "$(dirname "$0")/.."

sanitize=0
for arg in "$@"; do
  case "$arg" in
    --sanitize) sanitize=1 ;;
    -h|--help) sed -n '2,4p' "$0"; exit 0 ;;
    *) echo "test.sh: unknown option '$arg' (try --help)" >&2; exit 2 ;;
  esac
done

./scripts/setup.sh
if [ "$sanitize" -eq 1 ]; then
  export BUILD_DIR=build-asan
  ./scripts/build.sh -DRAD_SANITIZE=ON -DRAD_BUILD_BENCHMARKS=OFF
else
  ./scripts/build.sh
fi
cd "${BUILD_DIR:-build}"
ctest --output-on-failure -j "$(nproc)" --timeout 600
