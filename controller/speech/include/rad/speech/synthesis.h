// Test speech made here: espeak-ng speaks a text, sox makes it the recognizer's format (16 kHz
// mono 16-bit) with 0.3 s of silence either side. For `rad asr evaluate`, the tests and the
// benchmark; both programs are Debian's (scripts/setup.sh installs them).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rad/speech/wav.h"

namespace rad::speech {

// Runs a program with its arguments, no shell, its output discarded; true when it exits 0.
bool RunQuietly(const std::vector<std::string>& argv);

// `text` in espeak-ng's `voice` at `speed_wpm`, written to `wav_path` (a scratch file beside it
// too) and read back; nullopt when espeak-ng or sox is missing or fails.
std::optional<Audio> Speak(const std::string& text, const std::string& wav_path,
                           const std::string& voice = "en-us", int speed_wpm = 175);

}  // namespace rad::speech
