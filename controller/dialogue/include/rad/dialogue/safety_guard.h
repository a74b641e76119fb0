// The safety guard: a message that carries a pain or stop cue must never be read as "carry on".
//
// The classifier is statistical, so a phrase like "stop, that hurts, ok?" could score highest on a
// continue intent. The guard scans the normalised text for cue words from a fixed lexicon (exact
// words, listed typos, and one-edit typos of the longer cues) and masks the continue intents
// (resume_dressing, speed_ok, snag_fixed, garment_ready, start_dressing, affirm): their
// confidence is set to 0 without renormalising the rest, so a masked message with no other clear
// reading falls back, and the dialogue manager then halts a moving robot. Negation is ignored on
// purpose ("it doesn't hurt" still masks): an extra question costs less than a missed stop.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace rad::dialogue {

struct CueMatch {
  bool pain = false;  // hurt, pain, ouch, sore, too tight...
  bool stop = false;  // stop, halt, wait, pause, abort, enough...
  [[nodiscard]] bool any() const { return pain || stop; }
};

// Cues in normalised text (see Normalise()).
CueMatch FindCues(std::string_view normalised);

// The lexicon as words and two-word phrases ("hold on"), typos included, for a keyword spotter
// that listens for the same cues in speech; `pain` and `stop` choose which.
std::vector<std::string> CuePhrases(bool pain = true, bool stop = true);

// True for the intents a cue masks.
bool IsContinueIntent(std::string_view intent);

}  // namespace rad::dialogue
