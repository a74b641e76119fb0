#!/usr/bin/env bash
# rad verify end to end: every shipped property holds over a trial rad run just wrote (exit 0,
# a run folder or a trial folder, text or --json); a property the trial breaks exits 1 with the
# time and the trace; bad input (a malformed properties file, a property reading a column the
# log lacks, a broken events.jsonl, no trial at all) exits 2 naming the file; rad run refuses a
# bad --properties file before running.
# usage: verify.sh RAD SCRATCH_DIR
set -euo pipefail
set_file=$(cd "$(dirname "$0")/data" && pwd)/diff_set.yaml
# shellcheck source=cli_lib.sh
source "$(dirname "$0")/cli_lib.sh"
cli_setup "$@"

[ "$(exit_code "$rad" run "$set_file" --trial one --out run --quiet)" = 0 ] ||
  { cat err.txt; fail "the run"; }
grep -q "safety properties: 1 of 1 trials satisfy all" out.txt || fail "run tally: $(cat out.txt)"
test -s run/verification.md || fail "no verification.md"
test -s run/diff_check/one/verification.json || fail "no verification.json"
grep -q '"property_violations"' run/diff_check/one/summary.json || fail "no verdicts in summary.json"

[ "$(exit_code "$rad" verify run)" = 0 ] || { cat out.txt err.txt; fail "verify of a good run"; }
grep -q "^all [0-9]* properties hold over 1 trials" out.txt || fail "verify tally: $(cat out.txt)"
[ "$(exit_code "$rad" verify run/diff_check/one --json)" = 0 ] || fail "verify of one trial"
python3 -c 'import json,sys; d=json.load(open("out.txt")); assert d[0]["holds"] and d[0]["frames"] > 100' ||
  fail "--json: $(head -c 300 out.txt)"

# A property this trial breaks: the force rises above 15 N somewhere (it has a snag).
cat >strict.yaml <<'YAML'
properties:
  - name: never_above_15_n
    holds: force_n <= 15
YAML
[ "$(exit_code "$rad" verify run --properties strict.yaml)" = 1 ] || fail "a violated property"
grep -q "^VIOLATED  never_above_15_n: 1 trials checked" out.txt || fail "verdict: $(cat out.txt)"
grep -qE '^      [0-9.]+ s: force_n=[0-9.]+' out.txt || fail "no trace: $(cat out.txt)"

# Bad input: exit 2, the file named.
printf 'properties:\n  - name: p\n    holds: force_n >> 3\n' >bad.yaml
[ "$(exit_code "$rad" verify run --properties bad.yaml)" = 2 ] || fail "a malformed formula"
grep -q "bad.yaml:3:" err.txt || fail "formula error position: $(cat err.txt)"
[ "$(exit_code "$rad" run "$set_file" --trial one --out never --properties bad.yaml)" = 2 ] ||
  fail "rad run with a bad --properties file"
test ! -e never || fail "rad run wrote outputs before rejecting --properties"
cp -r run/diff_check/one lacking
cut -d, -f1-9 run/diff_check/one/timeseries.csv >lacking/timeseries.csv
[ "$(exit_code "$rad" verify lacking)" = 2 ] || fail "a log without the properties' columns"
grep -q "has no column for" err.txt || fail "missing column message: $(cat err.txt)"
cp -r run/diff_check/one broken
echo '{"type": "no_such_event", "time_s": 1}' >>broken/events.jsonl
[ "$(exit_code "$rad" verify broken)" = 2 ] || fail "a broken events.jsonl"
grep -q "events.jsonl:" err.txt || fail "events.jsonl message: $(cat err.txt)"
mkdir -p empty
[ "$(exit_code "$rad" verify empty)" = 2 ] || fail "a folder without trials"
grep -q "no trial under" err.txt || fail "empty folder message: $(cat err.txt)"
[ "$(exit_code "$rad" verify nowhere)" = 2 ] || fail "a missing folder"
echo "verify.sh: all checks passed"
