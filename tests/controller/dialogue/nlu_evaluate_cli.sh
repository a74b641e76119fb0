#!/bin/sh
# rad nlu evaluate: table on stdout, JSON report on request, exit 2 with file:line on bad input.
# Usage: nlu_evaluate_cli.sh path/to/rad models/dialogue scratch-folder
set -eu
rad="$1"; data="$2"; tmp="$3"
mkdir -p "$tmp"
out=$("$rad" nlu evaluate --test "$data/test_nlu.yml" --json "$tmp/nlu_eval.json")
echo "$out" | grep -q 'accuracy' || { echo "no accuracy: $out"; exit 1; }
echo "$out" | grep -q 'Confusion matrix' || { echo "no confusion matrix: $out"; exit 1; }
grep -q '"confusion_matrix"' "$tmp/nlu_eval.json" || { echo "no JSON report"; exit 1; }
echo "$out" | grep -q 'Entity evaluation' || { echo "no entity figures: $out"; exit 1; }
grep -q '"entity_report"' "$tmp/nlu_eval.json" || { echo "no JSON entity report"; exit 1; }
oos=$("$rad" nlu evaluate --test "$data/test_out_of_scope.yml")
echo "$oos" | grep -q 'out-of-scope examples answered out_of_scope or nlu_fallback' ||
  { echo "no out-of-scope line: $oos"; exit 1; }
printf 'nlu:\n- intent: affirm\n  examples: |\n    - yes\n- intent: deny\n' > "$tmp/bad_test_nlu.yml"
set +e
err=$("$rad" nlu evaluate --test "$tmp/bad_test_nlu.yml" 2>&1)
code=$?
set -e
[ "$code" -eq 2 ] || { echo "exit code $code for a bad test file"; exit 1; }
echo "$err" | grep -q "bad_test_nlu.yml:5" || { echo "message: $err"; exit 1; }
echo ok
