#!/usr/bin/env bash
# Bad input for every rad command: exit code 2, a message naming the file (and line where there is
# one), no crash, nothing half-written; streamed input answers each bad line and goes on.
# usage: bad_input.sh RAD SCRATCH_DIR CASE      (CASE: one of the functions case_* below, or all)
set -euo pipefail
if [ $# -ne 3 ]; then
  echo "usage: $0 RAD SCRATCH_DIR CASE" >&2
  exit 2
fi
models=$(cd "$(dirname "$0")/../../models" && pwd)
# shellcheck source=cli_lib.sh
source "$(dirname "$0")/cli_lib.sh"
scratch=$2/$3
cli_setup "$1" "$scratch"

# expect CODE PATTERN CMD...: runs CMD, checks its exit code and that stderr matches PATTERN
# (an extended regular expression); a sanitizer report or a signal fails the case.
expect() {
  local want=$1 pattern=$2
  shift 2
  local code
  code=$(exit_code "$@")
  [ "$code" -eq "$want" ] || { cat err.txt >&2; fail "$* exited $code, expected $want"; }
  grep -qE -- "$pattern" err.txt || { cat err.txt >&2; fail "$*: stderr does not match '$pattern'"; }
}

absent() { [ ! -e "$1" ] || fail "$1 was written although the command failed"; }

# Input files, each broken in one way.
make_inputs() {
  : >empty.yaml
  head -c 512 /dev/urandom >garbage.yaml
  printf 'set: x\ntrials:\n  - id: a\n    seed: 1\n\x00\x01\x02\xff' >nul.yaml
  printf 'set: x\ntrials:\n  - id: a\n    seed: fast\n' >wrongtype.yaml
  printf 'set: x\ntrials:\n  - id: a\n    seed: 1\n    time_limit_s: -4\n' >range.yaml
  printf 'set: x\ntrials:\n  - id: a\n    seed: 1\n    colour: blue\n' >unknown.yaml
  printf 'set: x\ntrials:\n  - id: a\n    seed: [1\n' >malformed.yaml
  printf 'set: x\ntrials:\n  - id: a\n    seed: 1\n' >good.yaml
}

case_validate() {
  make_inputs
  expect 2 'missing\.yaml: cannot open' "$rad" validate missing.yaml
  expect 2 'empty\.yaml:1:1: the file is empty' "$rad" validate empty.yaml
  expect 2 'garbage\.yaml:[0-9]+:[0-9]+: ' "$rad" validate garbage.yaml
  expect 2 'nul\.yaml:5:1: binary data' "$rad" validate nul.yaml
  expect 2 'wrongtype\.yaml:4:11: .*whole number' "$rad" validate wrongtype.yaml
  expect 2 'range\.yaml:5:19: .*out of range' "$rad" validate range.yaml
  expect 2 "unknown\\.yaml:5:5: unknown key '[^']*colour'" "$rad" validate unknown.yaml
  expect 2 'malformed\.yaml:[0-9]+:[0-9]+: malformed YAML' "$rad" validate malformed.yaml
  expect 2 "$scratch: is a folder" "$rad" validate "$scratch"
  # One bad file among good ones: every file is reported, the exit code is still 2.
  expect 2 'range\.yaml:5:19' "$rad" validate good.yaml range.yaml good.yaml
  grep -c ': ok' out.txt | grep -qx 2 || fail "validate did not report both good files"
  expect 2 'required' "$rad" validate
}

case_run() {
  make_inputs
  local f
  for f in empty garbage nul wrongtype range unknown malformed; do
    expect 2 "$f\\.yaml:[0-9]+:[0-9]+: " "$rad" run "$f.yaml" --out "out_$f" --quiet
    absent "out_$f"
  done
  expect 2 'missing\.yaml' "$rad" run missing.yaml --out out_missing --quiet
  absent out_missing
  expect 2 "no trial 'nope'" "$rad" run good.yaml --trial nope --out out_trial --quiet
  absent out_trial
  expect 2 'jobs' "$rad" run good.yaml --jobs 0 --out out_jobs --quiet
  absent out_jobs
  expect 2 'render' "$rad" run good.yaml --render sideways --out out_render --quiet
  absent out_render
  expect 2 'seed' "$rad" run good.yaml --seed -3 --out out_seed --quiet
  absent out_seed
  expect 2 'max-trials' "$rad" run good.yaml --max-trials 0 --out out_max --quiet
  absent out_max
}

case_paper() {
  expect 2 'jobs' "$rad" paper --jobs 100 --out out_paper --quiet
  absent out_paper
  expect 2 'quality' "$rad" paper --quality ultra --out out_paper --quiet
  absent out_paper
}

case_scene_export() {
  make_inputs
  expect 2 'cannot write /nonexistent/dir/scene\.xml' \
    "$rad" scene export --out /nonexistent/dir/scene.xml
  mkdir folder
  expect 2 'cannot write folder' "$rad" scene export --out folder
  [ -z "$(ls -A folder)" ] || fail "scene export wrote into a folder given as --out"
  expect 2 "no posture named 'nosuch'" "$rad" scene export --out s1.xml --posture nosuch
  absent s1.xml
  local f
  for f in empty garbage nul range unknown malformed; do
    expect 2 "$f\\.yaml:[0-9]+:[0-9]+: " "$rad" scene export --out "s_$f.xml" --config "$f.yaml"
    absent "s_$f.xml"
  done
  expect 2 'missing\.yaml: cannot open' "$rad" scene export --out s2.xml --config missing.yaml
  absent s2.xml
  expect 2 'required' "$rad" scene export
  # A read-only folder (root may write anyway: then there is nothing to check).
  mkdir ro
  chmod 555 ro
  if ! touch ro/probe 2>/dev/null; then
    expect 2 'cannot write ro/scene\.xml' "$rad" scene export --out ro/scene.xml
    [ -z "$(ls -A ro)" ] || fail "scene export left a file in a read-only folder"
  fi
  rm -f ro/probe
  chmod 755 ro
  # An existing file is left as it was when the export fails.
  echo keep >kept.xml
  expect 2 "no posture named 'nosuch'" "$rad" scene export --out kept.xml --posture nosuch
  [ "$(cat kept.xml)" = keep ] || fail "a failed export changed the existing file"
}

# A copy of the shipped dialogue data with one file replaced.
dialogue_with() {
  local name=$1 dir=$2
  mkdir -p "$dir"
  cp "$models/dialogue/nlu.yml" "$models/dialogue/domain.yml" "$models/dialogue/config.yml" "$dir/"
  cat >"$dir/$name"
}

case_nlu_data() {
  make_inputs
  expect 2 '/nonexistent/nlu\.yml: cannot open' "$rad" nlu parse --data /nonexistent
  dialogue_with nlu.yml d1 <empty.yaml
  expect 2 'd1/nlu\.yml:1:1: the file is empty' "$rad" nlu parse --data d1
  dialogue_with nlu.yml d2 <nul.yaml
  expect 2 'd2/nlu\.yml:5:1: binary data' "$rad" nlu parse --data d2
  printf 'version: "3.1"\nnlu:\n- intent: fly_away\n  examples: |\n    - up\n' | dialogue_with nlu.yml d3
  expect 2 "d3/nlu\\.yml:3:[0-9]+: .*fly_away" "$rad" nlu parse --data d3
  printf 'version: "3.1"\nnlu:\n- intent: affirm\n  examples: [yes]\n' | dialogue_with nlu.yml d4
  expect 2 'd4/nlu\.yml:4:[0-9]+: ' "$rad" nlu parse --data d4
  printf 'version: "3.1"\nnlu:\n- intent: affirm\n  colour: red\n' | dialogue_with nlu.yml d5
  expect 2 "d5/nlu\\.yml:4:[0-9]+: .*colour" "$rad" nlu parse --data d5
  sed 's/epochs: 40/epochs: -3/' "$models/dialogue/config.yml" | dialogue_with config.yml d6
  expect 2 'd6/config\.yml:[0-9]+:[0-9]+: .*epochs' "$rad" nlu parse --data d6
  head -c 300 /dev/urandom | tr -d '\n' | dialogue_with domain.yml d7
  expect 2 'd7/domain\.yml:[0-9]+:[0-9]+: ' "$rad" nlu parse --data d7
  expect 2 'missing\.yml: cannot open' "$rad" nlu evaluate --test missing.yml
  expect 2 'garbage\.yaml:[0-9]+:[0-9]+: ' "$rad" nlu evaluate --test garbage.yaml
  expect 2 'cannot write /nonexistent/dir/report\.json' \
    "$rad" nlu evaluate --test "$models/dialogue/test_nlu.yml" --json /nonexistent/dir/report.json
  expect 2 'required' "$rad" nlu evaluate
}

# rad nlu parse: every input line gets exactly one JSON line; bad lines an "error" naming the line.
case_nlu_stream() {
  {
    echo "yes please"
    head -c 5000 /dev/zero | tr '\0' 'a'
    echo
    printf '\xc3\x28 not utf-8\n'
    printf '\xed\xa0\x80 a surrogate\n'
    printf 'stop\x1b[2J now\n'
    printf 'nul\x00byte\n'
    printf 'bell\x07\n'
    printf '\n'
    printf 'crlf line\r\n'
    echo "that hurts my arm"
    printf 'no newline at the end'
  } >stream.txt
  local code=0
  "$rad" nlu parse <stream.txt >out.jsonl 2>err.txt || code=$?
  [ "$code" -eq 0 ] || { cat err.txt >&2; fail "nlu parse exited $code on a stream with bad lines"; }
  python3 - out.jsonl <<'PY'
import json, sys
lines = open(sys.argv[1], encoding="utf-8").read().splitlines()
assert len(lines) == 11, f"{len(lines)} output lines for 11 input lines"
objs = [json.loads(l) for l in lines]
errors = {i + 1: o for i, o in enumerate(objs) if "error" in o}
assert sorted(errors) == [2, 3, 4, 5, 6, 7], f"error lines {sorted(errors)}"
for n, o in errors.items():
    assert o["line"] == n, f"line {n} reported as {o['line']}"
assert "bytes long" in errors[2]["error"]
assert "UTF-8" in errors[3]["error"] and "UTF-8" in errors[4]["error"]
assert "control character" in errors[5]["error"]
assert objs[0]["intent"]["name"] == "affirm", objs[0]
assert objs[7]["intent"]["name"] == "nlu_fallback", objs[7]
assert objs[8]["text"] == "crlf line", objs[8]
assert objs[9]["intent"]["name"] == "report_pain", objs[9]
assert objs[10]["text"] == "no newline at the end", objs[10]
PY
  # A very long line (1 MiB) does not stop the stream either.
  { head -c 1048576 /dev/zero | tr '\0' 'x'; echo; echo "no"; } >long.txt
  "$rad" nlu parse <long.txt >long.jsonl
  [ "$(wc -l <long.jsonl)" -eq 2 ] || fail "a 1 MiB line did not give exactly one answer"
  grep -q '"error"' <(head -1 long.jsonl) || fail "the 1 MiB line got no error"
  grep -q '"deny"' <(tail -1 long.jsonl) || fail "the line after the 1 MiB line was not parsed"
}

case_usage() {
  expect 2 'subcommand' "$rad"
  expect 2 'subcommand|nosuch' "$rad" nosuch
  expect 2 'frobnicate' "$rad" validate --frobnicate x.yaml
}

case_hw() {
  make_inputs
  "$rad" hw --help >/dev/null 2>&1 || { echo "rad hw is not built here: nothing to check"; return; }
  expect 2 'missing\.yaml' "$rad" hw --dry-run --scenario missing.yaml
  local f
  for f in empty garbage nul wrongtype range unknown; do
    expect 2 "$f\\.yaml:[0-9]+:[0-9]+: " "$rad" hw --dry-run --scenario "$f.yaml"
  done
}

if [ "$3" = all ]; then
  for c in $(declare -F | awk '{print $3}' | grep '^case_'); do
    echo "== ${c#case_}"
    (case_"${c#case_}") || exit 1
  done
else
  declare -F "case_$3" >/dev/null || { echo "unknown case '$3'" >&2; exit 2; }
  "case_$3"
fi
echo "ok: $3"
