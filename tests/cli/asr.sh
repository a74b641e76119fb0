#!/usr/bin/env bash
# rad asr transcribe on bad audio: a missing, empty, non-WAV, wrong-rate or truncated file gives
# exit 2 and a message naming it (the good files beside it are still transcribed); silence gives
# no intent. Usage: asr.sh RAD SCRATCH_DIR
set -euo pipefail
source "$(dirname "$0")/cli_lib.sh"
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
fi
echo "asr: bad audio refused by name, silence says nothing, a spoken session logged"
