#!/usr/bin/env bash
# Builds the libFuzzer programs (clang, ASan + UBSan) into build-fuzz/ and runs each target for
# SECONDS with its seed corpus from tests/fuzz/corpus/<target>/; prints executions and crashes.
# usage: ./scripts/fuzz.sh [SECONDS] [TARGET...]   (default 60 s, every target; 0: build only)
#   targets: scenario controller_config nlu_data nlu_parse sim_config rasa_api
# New inputs the fuzzer finds go to build-fuzz/fuzz/corpus/<target>/ (not the source tree);
# crash inputs are written as build-fuzz/fuzz/crash-<target>-*. Exit code 1 when any target crashed.
set -euo pipefail
cd "$(dirname "$0")/.."
case "${1:-}" in -h|--help) sed -n '2,7p' "$0"; exit 0 ;; esac
seconds=${1:-60}
[[ "$seconds" =~ ^[0-9]+$ ]] || { echo "fuzz.sh: SECONDS must be a whole number" >&2; exit 2; }
shift $(( $# > 0 ? 1 : 0 ))
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scenario controller_config nlu_data nlu_parse sim_config rasa_api robot_protocol
  person_link)

build_dir=build-fuzz
CC=clang CXX=clang++ cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRAD_FUZZ=ON \
  -DRAD_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build_dir" -j "${RAD_BUILD_JOBS:-$(nproc)}" \
  --target "${targets[@]/#/fuzz_}"

[ "$seconds" -gt 0 ] || exit 0
work=$build_dir/fuzz
mkdir -p "$work"
crashed=0
printf '%-18s %12s %10s  %s\n' target executions crashes notes
for t in "${targets[@]}"; do
  mkdir -p "$work/corpus/$t"
  log=$work/$t.log
  code=0
  # One process; stop at the first crash so its input is kept; leaks count as crashes too.
  "$build_dir/bin/fuzz_$t" "$work/corpus/$t" "tests/fuzz/corpus/$t" \
    -max_total_time="$seconds" -max_len=8192 -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$work/crash-$t-" >"$log" 2>&1 || code=$?
  runs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$' || true)
  [ -n "$runs" ] || runs=$(grep -oE '^#[0-9]+' "$log" | tail -1 | tr -d '#' || true)
  crashes=$(find "$work" -maxdepth 1 -name "crash-$t-*" -o -maxdepth 1 -name "leak-$t-*" \
    -o -maxdepth 1 -name "timeout-$t-*" -o -maxdepth 1 -name "oom-$t-*" | wc -l)
  note=""
  if [ "$code" -ne 0 ]; then
    crashed=1
    note="exit $code: $(grep -m1 -E 'ERROR:|runtime error:|==[0-9]+==' "$log" || echo "see $log")"
  fi
  printf '%-18s %12s %10s  %s\n' "$t" "${runs:-?}" "$crashes" "$note"
done
echo "logs and crash inputs in $work/"
exit "$crashed"
