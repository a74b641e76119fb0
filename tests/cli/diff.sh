#!/usr/bin/env bash
# rad diff end to end: a rerun with another --jobs shows nothing (exit 0); a different hazardous
# threshold shows (exit 1, the changed figures named); --baseline after rad run does the same;
# bad input (a missing folder, a run of other sets, a bad tolerance file) exits 2 with a message.
# usage: diff.sh RAD SCRATCH_DIR
set -euo pipefail
set_file=$(cd "$(dirname "$0")/data" && pwd)/diff_set.yaml
# shellcheck source=cli_lib.sh
source "$(dirname "$0")/cli_lib.sh"
cli_setup "$@"

[ "$(exit_code "$rad" run "$set_file" --out base --jobs 1 --quiet)" = 0 ] || fail "the baseline run"
[ "$(exit_code "$rad" run "$set_file" --out again --jobs 2 --quiet)" = 0 ] || fail "the rerun"
[ "$(exit_code "$rad" diff base again)" = 0 ] || { cat out.txt; fail "a rerun with --jobs 2 differs"; }
grep -q "2 trials, .* figures compared, nothing changed beyond tolerance" out.txt ||
  fail "the tally of an unchanged rerun: $(cat out.txt)"

sed 's/^controller: {}/controller: {force: {hazardous_n: 30}}/' "$set_file" >lower.yaml
[ "$(exit_code "$rad" run lower.yaml --out lower --quiet --baseline base)" = 1 ] ||
  { cat out.txt err.txt; fail "--baseline did not report the lower threshold"; }
grep -qE '^diff_check/(one|two): .*force_n\[0\] .* -> ' out.txt ||
  fail "the changed peak force is not named: $(cat out.txt)"
grep -qE 'changed beyond tolerance$' out.txt || fail "no tally: $(cat out.txt)"
[ "$(exit_code "$rad" diff base lower)" = 1 ] || fail "rad diff did not report the lower threshold"
# A wide enough band hides the force change but not the counts or times it came with.
printf 'force_n: 100\ntime_s: 100\nrelative: 1\n' >wide.yaml
c=$(exit_code "$rad" diff base lower --tolerance wide.yaml)
if grep -qE 'force_n' out.txt; then fail "a 100 N band still reports forces: $(cat out.txt)"; fi
[ "$c" = 0 ] || grep -qE '\(exact\)$' out.txt || fail "wide bands: exit $c, $(cat out.txt)"

# Bad input: exit 2 and a message naming what is wrong; nothing is written.
[ "$(exit_code "$rad" diff base nowhere)" = 2 ] || fail "a missing run folder"
grep -q "nowhere: no such run folder" err.txt || fail "missing folder message: $(cat err.txt)"
mkdir -p other/elsewhere/t1
echo '{"elsewhere": {}}' >other/summary.json
echo '{"outcome": "completed"}' >other/elsewhere/t1/summary.json
[ "$(exit_code "$rad" diff base other)" = 2 ] || fail "runs of different sets"
grep -q "different sets" err.txt || fail "different sets message: $(cat err.txt)"
cp -r base missing && rm -rf missing/diff_check/two
[ "$(exit_code "$rad" diff base missing)" = 2 ] || fail "a missing trial"
grep -q "missing from the run: two" err.txt || fail "missing trial message: $(cat err.txt)"
echo '{"diff_check": ' >broken.json && cp -r base broken && cp broken.json broken/summary.json
[ "$(exit_code "$rad" diff base broken)" = 2 ] || fail "an unreadable summary"
grep -q "not valid JSON" err.txt || fail "unreadable summary message: $(cat err.txt)"
printf 'force_n: 1\nforces: 2\n' >unknown.yaml
[ "$(exit_code "$rad" diff base again --tolerance unknown.yaml)" = 2 ] || fail "an unknown tolerance key"
grep -qE "unknown.yaml:2:1: .*unknown key 'forces'" err.txt || fail "unknown key: $(cat err.txt)"
printf 'force_n: -1\n' >negative.yaml
[ "$(exit_code "$rad" diff base again --tolerance negative.yaml)" = 2 ] || fail "a negative band"
printf 'force_n: [1\n' >malformed.yaml
[ "$(exit_code "$rad" diff base again --tolerance malformed.yaml)" = 2 ] || fail "malformed YAML"
grep -q "malformed.yaml:" err.txt || fail "malformed YAML message: $(cat err.txt)"
[ "$(exit_code "$rad" run "$set_file" --out base --baseline base --quiet)" = 2 ] ||
  fail "--baseline as its own output folder"
echo "diff.sh: all cases passed"
