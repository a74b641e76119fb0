#!/usr/bin/env bash
# Builds and runs every Google Benchmark program (build/bench/*), writes their JSON to
# results/bench/latest.json and prints a table. Figures are medians on this machine; see
# BENCHMARKS.md for the recorded ones.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh >/dev/null
./scripts/build.sh >/dev/null
mkdir -p results/bench
out=results/bench/latest.json
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
build_dir=${BUILD_DIR:-build}
for b in "$build_dir"/bench/*; do
  [ -x "$b" ] || continue
  name=$(basename "$b")
  echo "== $name" >&2
  "$b" --benchmark_repetitions=${BENCH_REPETITIONS:-3} --benchmark_report_aggregates_only=true \
       --benchmark_out="$tmp/$name.json" --benchmark_out_format=json "$@"
done
/usr/bin/python3 - "$tmp" "$out" <<'PY'
import json, pathlib, sys
runs = []
context = None
for f in sorted(pathlib.Path(sys.argv[1]).glob("*.json")):
    text = f.read_text().strip()
    if not text:  # a program whose benchmarks the filter left out writes nothing
        continue
    d = json.loads(text)
    context = context or d.get("context")
    runs += d.get("benchmarks", [])
pathlib.Path(sys.argv[2]).write_text(json.dumps({"context": context, "benchmarks": runs}, indent=1))
print(f"{'benchmark':55s} {'real':>12s} {'cpu':>12s}  counters")
for b in runs:
    if b.get("aggregate_name", "median") != "median":
        continue
    extra = {k: v for k, v in b.items() if isinstance(v, float) and k not in
             ("real_time", "cpu_time", "iterations", "repetitions", "repetition_index", "threads")}
    counters = " ".join(f"{k}={v:.4g}" for k, v in extra.items())
    print(f"{b['name']:55s} {b['real_time']:10.3g}{b['time_unit']:>2s} {b['cpu_time']:10.3g}{b['time_unit']:>2s}  {counters}")
print(f"written: {sys.argv[2]}")
PY
