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
# Small talk is out of scope; a pain report names its body part.
out=$(printf "what's the weather like today\nmy elbow hurts\n" | "$rad" nlu parse)
printf '%s\n' "$out" | sed -n 1p | grep -q '"name":"out_of_scope"' || { echo "oos: $out"; exit 1; }
printf '%s\n' "$out" | sed -n 2p |
  grep -q '"entities":\[{"confidence_entity":[0-9.e-]*,"end":8,"entity":"body_part","extractor":"LinearEntityExtractor","start":3,"value":"elbow"}\]' ||
  { echo "entity: $out"; exit 1; }
# A lab's own project: a data/ folder, intents the dialogue does not know, no config.yml.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/data"
printf 'version: "3.1"\nintents:\n  - greet\n  - order_tea\nentities:\n  - drink\n' > "$tmp/domain.yml"
printf 'version: "3.1"\nnlu:\n- intent: greet\n  examples: |\n    - hello\n    - hi there\n' > "$tmp/data/a.yml"
printf 'nlu:\n- intent: order_tea\n  examples: |\n    - a cup of [earl grey](drink) please\n    - some [green tea]{"entity": "drink"} for me\n' > "$tmp/data/b.yml"
printf 'version: "3.1"\nstories:\n- story: s\n  steps:\n  - intent: greet\n' > "$tmp/data/stories.yml"
out=$(printf 'hello\na cup of green tea please\n' | "$rad" nlu parse --data "$tmp")
printf '%s\n' "$out" | sed -n 1p | grep -q '"intent":{"confidence":[0-9.e-]*,"name":"greet"}' || { echo "greet: $out"; exit 1; }
printf '%s\n' "$out" | sed -n 2p | grep -q '"entity":"drink".*"value":"green tea"' || { echo "drink: $out"; exit 1; }
# A missing data folder is an input error (exit 2) naming the file.
set +e
err=$(echo hi | "$rad" nlu parse --data /nonexistent-rad-data 2>&1)
code=$?
set -e
[ "$code" -eq 2 ] || { echo "exit code $code for a missing data folder"; exit 1; }
echo "$err" | grep -q '/nonexistent-rad-data/nlu.yml' || { echo "message: $err"; exit 1; }
echo ok
