#!/usr/bin/env bash
# Replays the paper on this machine: installs the Debian packages (./scripts/setup.sh), builds
# rad (./scripts/build.sh), runs `rad paper` into results/paper/ with one plot per representative
# trial, and says where everything landed.
#   ./scripts/run-paper.sh                        the four trial sets, $(nproc) trials at once
#   ./scripts/run-paper.sh --render video         extra arguments go to `rad paper`
#   ./scripts/run-paper.sh --out DIR --jobs 2     (--out and --jobs replace the defaults)
# Exit code: rad paper's. 0: every figure within the paper's reference; 1: some figure outside
# it (still a completed run: the tables and logs are all written); 2: usage or input error.
set -euo pipefail
cd "$(dirname "$0")/.."

out=results/paper
jobs=$(nproc)
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=${2:?--out needs a folder}; shift 2 ;;
    --out=*) out=${1#--out=}; shift ;;
    --jobs) jobs=${2:?--jobs needs a number}; shift 2 ;;
    --jobs=*) jobs=${1#--jobs=}; shift ;;
    -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
    *) extra+=("$1"); shift ;;
  esac
done

./scripts/setup.sh
./scripts/build.sh
rad=${BUILD_DIR:-build}/bin/rad

echo "run-paper: $rad paper --out $out --jobs $jobs ${extra[*]}"
start=$(date +%s)
set +e
"$rad" paper --out "$out" --jobs "$jobs" "${extra[@]}"
code=$?
set -e
elapsed=$(( $(date +%s) - start ))

if [ "$code" -eq 0 ] || [ "$code" -eq 1 ]; then
  echo
  echo "run-paper: replay finished in ${elapsed} s; outputs in $out/:"
  w=$(( ${#out} + 24 ))
  row() { printf "  %-${w}s %s\n" "$1" "$2"; }
  row "$out/index.html" "the report to open in a browser: trials, comparison, plots, a page per trial"
  row "$out/tables.md (.csv, .tex)" "the paper's Tables 2, 4, 5, 6 and 7, computed from the logs"
  row "$out/comparison.md" "every figure beside the paper's, with its rule, origin (protocol or measured) and pass/fail"
  row "$out/summary.json" "the same figures, machine-readable"
  row "$out/verification.md" "every safety property over every trial, in the tick and over the logs"
  row "$out/plots/" "one plot per representative trial (scripts/plot_trial.py)"
  row "$out/SET/TRIAL/" "events.log, events.jsonl, timeseries.csv, scenario.resolved.yaml,"
  row "" "summary.json, verification.json, index.html (and stills/ or video.mp4 with --render)"
fi
case "$code" in
  0) echo "run-paper: every figure is within the paper's reference (exit 0)" ;;
  1) echo "run-paper: the run completed; some figures fall outside the paper's reference" \
          "(exit 1): see $out/comparison.md" ;;
  *) echo "run-paper: rad paper failed (exit $code)" >&2 ;;
esac
exit "$code"
