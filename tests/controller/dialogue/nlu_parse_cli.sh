#!/bin/sh
# rad nlu parse: one JSON object per stdin line; a bad line gets an "error" object and the stream
# goes on. Usage: nlu_parse_cli.sh path/to/rad
set -eu
rad="$1"
out=$(printf 'slow down please\n\001bad\nouch\n' | "$rad" nlu parse)
lines=$(printf '%s\n' "$out" | wc -l)
[ "$lines" -eq 3 ] || { echo "expected 3 lines, got $lines: $out"; exit 1; }
printf '%s\n' "$out" | sed -n 1p | grep -q '"intent":{"confidence":[0-9.e-]*,"name":"more_gentle"}' ||
  { echo "line 1: $out"; exit 1; }
printf '%s\n' "$out" | sed -n 1p | grep -q '"entities":\[\]' || { echo "entities: $out"; exit 1; }
printf '%s\n' "$out" | sed -n 2p | grep -q '"error"' || { echo "line 2: $out"; exit 1; }
printf '%s\n' "$out" | sed -n 3p | grep -q '"name":"report_pain"' || { echo "line 3: $out"; exit 1; }
# A missing data folder is an input error (exit 2) naming the file.
set +e
err=$(echo hi | "$rad" nlu parse --data /nonexistent-rad-data 2>&1)
code=$?
set -e
[ "$code" -eq 2 ] || { echo "exit code $code for a missing data folder"; exit 1; }
echo "$err" | grep -q '/nonexistent-rad-data/nlu.yml' || { echo "message: $err"; exit 1; }
echo ok
