#!/usr/bin/env bash
# rad study end to end: a small study runs and writes study.json and report.md; run again after
# losing a trial, or after kill -9 in the middle, it runs only what is missing and study.json is
# byte-identical; three shards (one job each) merged give the same study.json as two jobs;
# another study in the same folder and a malformed study file exit 2 with a message.
# usage: study.sh RAD SCRATCH_DIR
set -euo pipefail
study=$(cd "$(dirname "$0")/data" && pwd)/tiny_study.yaml
# shellcheck source=cli_lib.sh
source "$(dirname "$0")/cli_lib.sh"
cli_setup "$@"

[ "$(exit_code "$rad" study "$study" --out s --jobs 2 --quiet)" = 0 ] || { cat err.txt; fail "the study"; }
grep -q "0 already done or in other shards, 4 to run" out.txt || fail "first run: $(cat out.txt)"
test -s s/study.json && test -s s/report.md || fail "no study.json or report.md"
if /usr/bin/python3 -c 'import matplotlib' 2>/dev/null; then
  test -s s/plots/study.png || fail "no plots/study.png: $(cat out.txt err.txt)"
fi
python3 - <<'PY' || fail "study.json: $(head -c 400 s/study.json)"
import json
d = json.load(open("s/study.json"))
assert [a["name"] for a in d["arms"]] == ["ask", "alone"]
assert d["paired_differences"][0]["arm"] == "alone"
assert len(d["paired_differences"][0]["completion_rate"]["ci95"]) == 2
assert d["arms"][0]["snags_mean"] >= 1.0, d["arms"][0]["snags_mean"]  # every trial has a snag
PY
# Trial 2 of every arm meets the same participant (common random numbers).
for key in posture reaction_delay_s fixing_time_s; do
  a=$(grep -m1 "      $key:" s/ask/t0002/scenario.resolved.yaml)
  b=$(grep -m1 "      $key:" s/alone/t0002/scenario.resolved.yaml)
  [ "$a" = "$b" ] || fail "arms differ in $key: '$a' vs '$b'"
done
cp s/study.json first.json
rm -rf s/alone/t0002
# Without --quiet and with stderr in a file (a log): plain progress lines, the last at the end.
[ "$(exit_code "$rad" study "$study" --out s)" = 0 ] || { cat err.txt; fail "the resumed study"; }
grep -q "3 already done or in other shards, 1 to run" out.txt || fail "resume: $(cat out.txt)"
grep -qE '^\[1/1\] [0-9.]+ trials/s, elapsed [0-9]+ s' err.txt || fail "no progress line in a log: $(cat err.txt)"
grep -q $'\r' err.txt && fail "a log got terminal redraws (carriage returns)"
cmp -s first.json s/study.json || fail "the resumed study.json differs from the uninterrupted one"

# Killed (kill -9) once a first trial is written, then run again: it finishes only what is
# missing, and study.json is the uninterrupted run's.
"$rad" study "$study" --out k --jobs 2 --quiet >/dev/null 2>&1 </dev/null &
pid=$!
for _ in $(seq 1 1200); do
  [ "$(find k -name dialogue.jsonl 2>/dev/null | wc -l)" -ge 1 ] && break
  sleep 0.05
done
kill -9 "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
finished=$(find k -name dialogue.jsonl | wc -l)
[ "$finished" -ge 1 ] && [ "$finished" -lt 4 ] || fail "the kill came at $finished finished trials"
[ "$(exit_code "$rad" study "$study" --out k --quiet)" = 0 ] || { cat err.txt; fail "after the kill"; }
grep -q "$finished already done or in other shards, $((4 - finished)) to run" out.txt ||
  fail "after the kill: $(cat out.txt)"
cmp -s first.json k/study.json || fail "study.json after a kill differs from the uninterrupted one"

# Three shards in their own folders, one job each (the third has no trial of this study: two per
# arm), merged: the same study.json as the single run with two jobs.
for k in 1 2 3; do
  [ "$(exit_code "$rad" study "$study" --out "shard$k" --shard "$k/3" --jobs 1 --quiet)" = 0 ] ||
    { cat err.txt; fail "shard $k/3"; }
done
grep -q "shard 3/3 done" out.txt || fail "a shard wrote results: $(cat out.txt)"
grep -q "4 already done or in other shards, 0 to run" out.txt || fail "shard 3/3: $(cat out.txt)"
[ "$(exit_code "$rad" study merge merged shard1 shard2 shard3)" = 0 ] || { cat err.txt; fail "merge"; }
grep -q "merged 4 trials" out.txt || fail "merge: $(cat out.txt)"
cmp -s first.json merged/study.json || fail "the merged study.json differs from the single run's"
[ "$(exit_code "$rad" study "$study" --shard 3/2)" = 2 ] || fail "--shard 3/2"

# Bad input: exit 2, the file or the folder named.
sed 's/^seed: 11/seed: 12/' "$study" >other.yaml
[ "$(exit_code "$rad" study other.yaml --out s)" = 2 ] || fail "another study in the same folder"
grep -q "holds another study" err.txt || fail "other study message: $(cat err.txt)"
sed 's/^  reaction_delay_s:/  reaction_time_s:/' "$study" >bad.yaml
[ "$(exit_code "$rad" study bad.yaml --out b)" = 2 ] || fail "an unknown population key"
grep -q "bad.yaml:9:3: unknown key 'population.reaction_time_s'" err.txt ||
  fail "unknown key message: $(cat err.txt)"
sed 's/{uniform: \[0.5, 1.0\]}/{uniform: [1.0, 0.5]}/' "$study" >bad2.yaml
[ "$(exit_code "$rad" study bad2.yaml --out b)" = 2 ] || fail "lo above hi"
grep -q "bad2.yaml:9:" err.txt || fail "lo above hi message: $(cat err.txt)"
# An arm's controller override out of range: refused before the folder is claimed, so the fixed
# file runs into the same folder.
sed 's/  - {name: alone, mode: autonomous}/  - {name: alone, mode: autonomous, controller: {snag: {hybrid_max_attempts: 0}}}/' \
  "$study" >bad3.yaml
[ "$(exit_code "$rad" study bad3.yaml --out b3 --quiet)" = 2 ] || fail "an arm's bad override"
grep -q "hybrid_max_attempts" err.txt || fail "bad override message: $(cat err.txt)"
test ! -e b3/study.yaml || fail "a refused study claimed its folder"
echo "study.sh: all checks passed"
