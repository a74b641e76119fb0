#!/usr/bin/env bash
# rad asr transcribe on bad audio: a missing, empty, non-WAV, wrong-rate or truncated file gives
# exit 2 and a message naming it (the good files beside it are still transcribed); silence gives
# no intent. Usage: asr.sh RAD SCRATCH_DIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/cli_lib.sh"
cli_setup "$@"

# 0.5 s of 16 kHz mono PCM16 silence, and the same header claiming more data than the file holds.
python3 - <<'PY'
import struct
def wav(path, rate=16000, channels=1, bits=16, frames=8000, claim=None):
    data = b"\0" * (frames * channels * bits // 8)
    size = len(data) if claim is None else claim
    hdr = b"RIFF" + struct.pack("<I", 36 + size) + b"WAVEfmt " + struct.pack(
        "<IHHIIHH", 16, 1, channels, rate, rate * channels * bits // 8, channels * bits // 8, bits)
    open(path, "wb").write(hdr + b"data" + struct.pack("<I", size) + data)
wav("silence.wav")
wav("rate44k.wav", rate=44100)
wav("stereo.wav", channels=2)
wav("truncated.wav", claim=64000)
open("text.wav", "w").write("not audio\n")
open("empty.wav", "w").close()
PY

for bad in missing.wav empty.wav text.wav rate44k.wav stereo.wav truncated.wav; do
  code=$(exit_code "$rad" asr transcribe silence.wav "$bad")
  [ "$code" = 2 ] || fail "$bad: exit $code, expected 2"
  grep -q "$bad" err.txt || fail "$bad: the message does not name the file: $(cat err.txt)"
  grep -q '"file":"silence.wav"' out.txt || fail "$bad: the good file beside it was not transcribed"
done
grep -q "44100 Hz; 16000 Hz needed" <("$rad" asr transcribe rate44k.wav 2>&1 || true) ||
  fail "the wrong rate is not explained"

code=$(exit_code "$rad" asr transcribe silence.wav)
[ "$code" = 0 ] || fail "silence: exit $code"
grep -q '"transcript":""' out.txt || fail "silence was heard as words: $(cat out.txt)"
grep -q '"intent":null' out.txt || fail "silence has an intent: $(cat out.txt)"
grep -q '"halt":false' out.txt || fail "silence halts: $(cat out.txt)"
# rad chat --voice: lines name recordings; what was heard reaches the chatbot and dialogue.jsonl
# keeps the recording and the transcript.
if command -v espeak-ng >/dev/null && command -v sox >/dev/null; then
  espeak-ng -v en-us -w raw.wav "could you help me with my jacket"
  sox raw.wav -r 16000 -c 1 -b 16 start.wav pad 0.3 0.3
  printf '%s\n' "$PWD/start.wav" "$PWD/missing.wav" > voice_script.txt
  code=0
  "$rad" chat --voice --out chat_out <voice_script.txt >chat.txt 2>&1 || code=$?
  [ "$code" = 0 ] || { cat chat.txt >&2; fail "rad chat --voice: exit $code"; }
  grep -q "missing.wav: cannot open" chat.txt || fail "chat --voice: the missing recording is not named"
  dialogue=$(ls chat_out/*/*/dialogue.jsonl)
  grep -q "\"audio\":\"$PWD/start.wav\"" "$dialogue" || fail "dialogue.jsonl lacks the recording"
  grep -q '"intent":"start_dressing"' "$dialogue" || fail "the spoken start was not understood"
  # A continuous stream: rad asr listen cuts it into utterances as they end; rad chat --listen
  # hears each at its time in the stream and dialogue.jsonl names where it was.
  espeak-ng -v en-us -w raw.wav "please stop"
  sox raw.wav -r 16000 -c 1 -b 16 stop.wav
  sox -n -r 16000 -c 1 -b 16 quiet.wav trim 0 1
  sox quiet.wav start.wav quiet.wav quiet.wav stop.wav quiet.wav -t raw stream.raw
  code=0
  cat stream.raw | "$rad" asr listen - >out.txt 2>err.txt || code=$?
  [ "$code" = 0 ] || fail "asr listen: exit $code: $(cat err.txt)"
  [ "$(wc -l < out.txt)" = 2 ] || fail "asr listen: expected two utterances: $(cat out.txt)"
  head -1 out.txt | grep -q '"file":"-@' || fail "asr listen: the utterance is not placed in the stream"
  head -1 out.txt | grep -q '"intent":"start_dressing"' || fail "asr listen: the start was not heard"
  tail -1 out.txt | grep -q '"halt":true' || fail "asr listen: the stop does not halt: $(tail -1 out.txt)"
  sox -n -r 44100 -c 1 -b 16 wrong.wav trim 0 1
  code=$(exit_code "$rad" asr listen wrong.wav)
  [ "$code" = 2 ] || fail "asr listen on a 44.1 kHz stream: exit $code, expected 2"
  grep -q "wrong.wav: 44100 Hz; 16000 Hz needed" err.txt || fail "asr listen: the format is not named"
  if command -v script >/dev/null; then  # stdin a terminal: refused, it cannot be the audio
    code=0
    script -qec "$rad chat --listen -" /dev/null >tty.txt 2>&1 </dev/null || code=$?
    [ "$code" = 2 ] || fail "chat --listen - on a terminal: exit $code, expected 2"
    grep -q "reads audio from stdin, which is a terminal" tty.txt || fail "chat --listen - on a terminal: $(cat tty.txt)"
  fi
  code=0
  "$rad" chat --listen stream.raw --out listen_out </dev/null >listen.txt 2>&1 || code=$?
  [ "$code" = 0 ] || { cat listen.txt >&2; fail "rad chat --listen: exit $code"; }
  dialogue=$(ls listen_out/*/*/dialogue.jsonl)
  grep -q '"audio":"stream.raw@' "$dialogue" || fail "chat --listen: dialogue.jsonl lacks the stream's place"
  grep -q '"intent":"start_dressing"' "$dialogue" || fail "chat --listen: the spoken start was not understood"
  grep -q '"request":"pause"' "$dialogue" || fail "chat --listen: the spoken stop did not pause"
fi
# rad asr adapt: a list without the columns is refused by line, a missing recording is named and
# the others used; too little speech leaves the model as shipped (exit 1); enough adapts it, and
# the folder is what --speaker takes.
printf 'file\ttext\nsilence.wav\tplease stop\n' > nocolumns.tsv
code=$(exit_code "$rad" asr adapt --prompts nocolumns.tsv --out sp_bad)
[ "$code" = 2 ] || fail "adapt without the columns: exit $code, expected 2"
grep -q "nocolumns.tsv:1: no 'path' column" err.txt || fail "adapt: the header is not explained: $(cat err.txt)"
printf 'client_id\tpath\tsentence\nx\tsilence.wav\tplease stop\nx\tgone.wav\tstop\n' > little.tsv
code=$(exit_code "$rad" asr adapt --prompts little.tsv --out sp_little)
[ "$code" = 1 ] || fail "adapt on half a second of silence: exit $code, expected 1"
grep -q "little.tsv:3: .*gone.wav" err.txt || fail "adapt: the missing recording is not named: $(cat err.txt)"
grep -q "left as shipped" err.txt || fail "adapt: too little speech is not said: $(cat err.txt)"
if command -v espeak-ng >/dev/null && command -v sox >/dev/null; then
  printf 'path\tsentence\n' > enrol.tsv
  n=0
  while IFS= read -r line; do
    espeak-ng -v en-us+f3 -w raw.wav "$line"
    sox raw.wav -r 16000 -c 1 -b 16 "enrol$n.wav" pad 0.3 0.3
    printf 'enrol%s.wav\t%s\n' "$n" "$line" >> enrol.tsv
    n=$((n + 1))
  done <<'PROMPTS'
please put my jacket on
the garment is in your gripper now
the sleeve is caught on my wrist
I will free the fabric for you
go a little slower please
that is much better thank you
please carry on with the dressing
no I would rather you did it
yes please go ahead
the jacket is stuck at my elbow
PROMPTS
  code=$(exit_code "$rad" asr adapt --prompts enrol.tsv --out sp_f3)
  [ "$code" = 0 ] || fail "adapt: exit $code: $(cat err.txt)"
  for f in means variances mllr keywords; do [ -s "sp_f3/$f" ] || fail "adapt: no sp_f3/$f"; done
  grep -q "Use it with --speaker sp_f3" out.txt || fail "adapt: the folder is not named: $(cat out.txt)"
  code=$(exit_code "$rad" asr transcribe --speaker sp_f3 start.wav)
  [ "$code" = 0 ] || fail "transcribe --speaker: exit $code: $(cat err.txt)"
  grep -q '"file":"start.wav"' out.txt || fail "transcribe --speaker said nothing"
  code=$(exit_code "$rad" asr transcribe --speaker "$PWD" start.wav)
  [ "$code" != 0 ] || fail "transcribe --speaker with a folder that is no adaptation: exit 0"
  # rad run --speaker: a scenario phrase given as a recording is heard with the adapted model.
  espeak-ng -v en-us+f3 -w raw.wav "abort the dressing"
  sox raw.wav -r 16000 -c 1 -b 16 abort.wav pad 0.3 0.3
  cp "$here/../controller/speech/spoken.yaml" spoken.yaml
  code=$(exit_code "$rad" run spoken.yaml --speaker sp_f3 --out run_sp --quiet)
  [ "$code" = 0 ] || fail "rad run --speaker: exit $code: $(cat err.txt)"
  grep -rq '"audio":"[^"]*abort.wav"' run_sp/spoken/trial_01/dialogue.jsonl ||
    fail "rad run --speaker: the recording is not in dialogue.jsonl"
  grep -rq "user_request" run_sp || fail "rad run --speaker: the spoken abort did not abort the trial"
  # ...and it is that folder that is heard with: a damaged copy fails the trial, naming it.
  mkdir -p sp_broken && cp sp_f3/* sp_broken/ && head -c 500 sp_f3/means > sp_broken/means
  code=$(exit_code "$rad" run spoken.yaml --speaker sp_broken --out run_broken --quiet)
  [ "$code" != 0 ] || fail "rad run --speaker with a damaged model: exit 0"
  grep -rq "sp_broken" err.txt run_broken 2>/dev/null || fail "rad run --speaker: the damaged folder is not named"
  code=$(exit_code "$rad" run spoken.yaml --speaker "$PWD/no_such_dir" --out run_sp2 --quiet)
  [ "$code" = 2 ] || fail "rad run --speaker with no such folder: exit $code, expected 2"
  # rad asr evaluate --adapt, small: the voice is adapted from training examples, then evaluated.
  code=$(exit_code "$rad" asr evaluate --adapt --adapt-utterances 20 --max-utterances 6 \
    --voices en-us --speeds 175 --noise clean --out eval_adapt)
  [ "$code" != 2 ] || fail "evaluate --adapt: exit 2: $(cat err.txt)"
  python3 - <<'PY' || fail "evaluate --adapt: evaluation.json is not as expected"
import json
e = json.load(open("eval_adapt/evaluation.json"))
assert e["adapted"] is True
a = e["adaptations"][0]
assert a["voice"] == "en-us" and a["recordings"] >= 15, a
assert a["log_likelihood_after"] > a["log_likelihood_before"], a
assert a["keywords"] and len(e["conditions"]) == 1, e["conditions"]
PY
  code=$(exit_code "$rad" asr evaluate --adapt --speaker sp_f3 --max-utterances 1)
  [ "$code" = 2 ] || fail "evaluate --adapt --speaker: exit $code, expected 2"
fi
echo "asr: bad audio refused by name, silence says nothing, a spoken session logged, adaptation"
