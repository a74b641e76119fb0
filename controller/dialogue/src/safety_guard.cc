#include "rad/dialogue/safety_guard.h"

#include <array>
#include <string_view>

#include "rad/dialogue/text.h"

namespace rad::dialogue {
namespace {

struct Cue {
  std::string_view word;
  bool fuzzy;  // also match one insertion, deletion or swap of neighbours (not substitutions:
               // they turn "abort" into "about" and "pause" into "cause")
};

// Words of pain or discomfort, with typos seen in chat.
constexpr std::array kPainCues = {
    Cue{"pain", false},      Cue{"pains", false},   Cue{"painful", true},
    Cue{"painfull", false},  Cue{"paiin", false},   Cue{"painn", false},
    Cue{"hurt", false},      Cue{"hurts", true},    Cue{"hurting", true},
    Cue{"hurst", false},     Cue{"hrts", false},    Cue{"hurtin", false},
    Cue{"ouch", false},      Cue{"ouchh", false},   Cue{"ow", false},
    Cue{"oww", false},       Cue{"owww", false},    Cue{"ache", false},
    Cue{"aches", false},     Cue{"aching", true},   Cue{"sore", false},
    Cue{"agony", true},      Cue{"tight", false},   Cue{"pinch", false},
    Cue{"pinches", false},   Cue{"pinching", true}, Cue{"sting", false},
    Cue{"stings", false},    Cue{"stinging", true}, Cue{"uncomfortable", true},
    Cue{"discomfort", true}, Cue{"uncomfy", false}, Cue{"cramp", false},
    Cue{"injured", true},    Cue{"burning", true},  Cue{"owie", false},
    Cue{"ouhc", false},      Cue{"argh", false},    Cue{"aargh", false},
    Cue{"aah", false},       Cue{"killing", false}, Cue{"squeezing", true},
};

// Words that ask the motion to stop, with typos.
constexpr std::array kStopCues = {
    Cue{"stop", false},     Cue{"stopp", false}, Cue{"stpo", false}, Cue{"sotp", false},
    Cue{"stoop", false},    Cue{"stahp", false}, Cue{"halt", false}, Cue{"wait", false},
    Cue{"wiat", false},     Cue{"waiit", false}, Cue{"pause", true}, Cue{"abort", true},
    Cue{"freeze", true},    Cue{"enough", true}, Cue{"quit", false}, Cue{"cancel", true},
    Cue{"emergency", true},
};

// Two-word cues, matched on consecutive tokens.
struct PhraseCue {
  std::string_view first;
  std::string_view second;
  bool pain;
};
constexpr std::array kPhraseCues = {
    PhraseCue{"hold", "on", false}, PhraseCue{"hold", "up", false},  PhraseCue{"hang", "on", false},
    PhraseCue{"no", "more", false}, PhraseCue{"too", "rough", true}, PhraseCue{"too", "hard", true},
};

// True when `a` becomes `b` by one insertion, one deletion or one swap of neighbours.
bool OneEditAway(std::string_view a, std::string_view b) {
  if (a.size() == b.size()) {
    std::size_t i = 0;
    while (i < a.size() && a[i] == b[i]) ++i;
    if (i == a.size()) return true;
    return i + 1 < a.size() && a[i] == b[i + 1] && a[i + 1] == b[i] &&
           a.substr(i + 2) == b.substr(i + 2);
  }
  if (a.size() + 1 == b.size()) std::swap(a, b);
  if (a.size() != b.size() + 1) return false;
  std::size_t i = 0;
  while (i < b.size() && a[i] == b[i]) ++i;
  return a.substr(i + 1) == b.substr(i);
}

template <std::size_t N>
bool Matches(const std::array<Cue, N>& cues, std::string_view token) {
  for (const Cue& cue : cues) {
    if (token == cue.word) return true;
    if (cue.fuzzy && token.size() >= 4 && OneEditAway(token, cue.word)) return true;
  }
  return false;
}

}  // namespace

std::vector<std::string> CuePhrases(bool pain, bool stop) {
  std::vector<std::string> out;
  if (pain) {
    for (const Cue& c : kPainCues) out.emplace_back(c.word);
  }
  if (stop) {
    for (const Cue& c : kStopCues) out.emplace_back(c.word);
  }
  for (const PhraseCue& c : kPhraseCues) {
    if (c.pain ? pain : stop) out.push_back(std::string(c.first) + " " + std::string(c.second));
  }
  return out;
}

CueMatch FindCues(std::string_view normalised) {
  CueMatch m;
  const std::vector<std::string_view> tokens = Tokens(normalised);
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    if (!m.pain && Matches(kPainCues, tokens[i])) m.pain = true;
    if (!m.stop && Matches(kStopCues, tokens[i])) m.stop = true;
    if (i + 1 < tokens.size()) {
      for (const PhraseCue& p : kPhraseCues) {
        if (tokens[i] == p.first && tokens[i + 1] == p.second) (p.pain ? m.pain : m.stop) = true;
      }
    }
  }
  return m;
}

bool IsContinueIntent(std::string_view intent) {
  return intent == "resume_dressing" || intent == "speed_ok" || intent == "snag_fixed" ||
         intent == "garment_ready" || intent == "start_dressing" || intent == "affirm";
}

}  // namespace rad::dialogue
