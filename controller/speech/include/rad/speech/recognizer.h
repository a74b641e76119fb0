// Speech to text for the chatbot, offline, with Debian's PocketSphinx (0.8/5prealpha) and its
// en-us acoustic model: a bigram language model of the dressing domain built at start-up from the
// chatbot's own training examples (models/dialogue/nlu.yml), and beside it a keyword spotter for
// the safety words (the stop and pain cues of the text safety guard that the dictionary knows),
// which can halt the robot on its own whatever the transcript says. The transcript then goes to
// the same NLU and dialogue as typed text.
#pragma once

#include <functional>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "rad/dialogue/dialogue_manager.h"
#include "rad/dialogue/intent_classifier.h"
#include "rad/dialogue/training_data.h"
#include "rad/speech/wav.h"

namespace rad::speech {

struct RecognizerOptions {
  // The acoustic model and pronouncing dictionary (Debian's pocketsphinx-en-us).
  std::string model_dir = "/usr/share/pocketsphinx/model/en-us";
  double language_weight = 6.5;  // PocketSphinx's -lw for the domain model
  // Keyword spotting threshold per phone of a safety phrase: a phrase of n phones is spotted above
  // this to the n (PocketSphinx's per-phrase threshold, a likelihood ratio). Lower hears more and
  // false-alarms more; per phone, because a short word ("ouch", two phones) hides in ordinary
  // speech far more often than a long one at the same threshold.
  double keyword_threshold = 1e-2;
  int n_best = 10;  // hypotheses kept beside the best [count]
  // A noise floor added before decoding, Gaussian, this standard deviation [16-bit steps; 30 is
  // -61 dBFS, below any microphone's own]. PocketSphinx's noise removal and voice activity
  // detection estimate the noise from the quietest frames, and digital silence (the exact zeros
  // of synthetic speech and of trimmed or padded recordings) throws them: on the chatbot's test
  // utterances spoken by espeak-ng, intent accuracy 0.60 without, 0.77 with 25 (0.75 at 40, 0.70
  // at 60). 0 adds nothing.
  double noise_floor = 30.0;
  // A speaker's adaptation of the acoustic model (speech::Adapt's folder, `rad asr adapt`), for
  // both decoders; empty: the model as shipped.
  std::string speaker;
  // Further PocketSphinx options for the transcribing decoder, as {"-beam", "1e-60"} pairs.
  std::vector<std::pair<std::string, std::string>> decoder_options;
  // The phrases the spotter listens for; empty: the speaker's calibrated list (`keywords` in the
  // `speaker` folder, written by `rad asr adapt`), else ShippedKeywords().
  std::vector<std::string> keywords;
};

// The acoustic features the decoders see for a recording (the noise floor added, the utterance's
// own cepstral mean removed, silence frames dropped by PocketSphinx's voice activity detection):
// `frames` rows of the streams' values one after the other (13 cepstra, their deltas, their
// double deltas for the en-us model).
struct Features {
  int frames = 0;
  std::vector<int> stream_lengths;  // values per stream
  std::vector<float> values;        // frames x sum(stream_lengths), frame-major
  [[nodiscard]] int dimension() const {
    int n = 0;
    for (const int l : stream_lengths) n += l;
    return n;
  }
};

// The text guard's stop and pain cues (dialogue::CuePhrases) as people say them, without its
// typing variants: what the keyword spotter may listen for.
std::vector<std::string> SpokenCues();

// Of SpokenCues(), those the spotter does not hear in ordinary speech with the en-us model as
// shipped: CalibrateKeywords on espeak-ng's renderings of the chatbot's training examples (two
// voices, two speeds; never the test utterances; README.md). The others are still caught in the
// transcript by the text guard.
std::vector<std::string> ShippedKeywords();

struct Transcript {
  std::string text;       // what was said, lower case; empty when nothing was (silence)
  double confidence = 0;  // the hypothesis' posterior probability [0, 1]
  std::vector<std::string> safety_words;  // the keyword spotter's hits, in order
  std::vector<std::string> alternatives;  // the next best hypotheses, best first (up to n_best)
  double decode_s = 0;                    // time spent decoding [s]
  double audio_s = 0;                     // length of the audio [s]
};

// The bigram model of `sentences` (lower-case words; words outside `vocabulary` dropped) as ARPA
// text: absolute discounting (D = 0.5), backed off to unigrams.
std::string DomainArpa(const std::vector<std::string>& sentences,
                       const std::set<std::string>& vocabulary);

// What the transcript says to the chatbot: of the best `vote` hypotheses, the classifier's
// probabilities summed pick the intent, and the best-ranked hypothesis read as that intent is the
// text handed on (a lone misheard word then rarely decides). Empty for an empty transcript.
std::string Understood(const Transcript& t, const dialogue::IntentClassifier& nlu, int vote = 3);

// What the chatbot is given for a spoken message: Understood's text. A safety word the spotter
// caught that the text does not carry reaches the dialogue beside it (dialogue::Heard's
// safety_words), which halts as for a typed "stop" while the intent stays the text's.
std::string ForChatbot(const Transcript& t, const dialogue::IntentClassifier& nlu);

// True when a spoken message must halt the robot: the spotter heard a safety word, or the
// transcript or `for_chatbot` (ForChatbot's text) carries a cue of the text guard.
bool Halts(const Transcript& t, const std::string& for_chatbot);

class Recognizer;

// For replays with recorded phrases (runner::RunOptions::listen): reads the WAV (AudioError naming
// it), transcribes it with a recognizer of the calling thread's own (built at its first use from
// `nlu`, about a second), fills `heard` and returns what the chatbot is given (ForChatbot).
// `nlu` and `classifier` must outlive every call.
std::function<std::string(const std::string& wav, dialogue::Heard* heard)> MakeReplayListener(
    const dialogue::NluData& nlu, const dialogue::IntentClassifier& classifier,
    const RecognizerOptions& options = {});

class Recognizer {
 public:
  // Builds the domain model from `nlu`'s examples and loads both decoders (about a second).
  // @throws std::runtime_error naming what is missing (the acoustic model, the dictionary).
  explicit Recognizer(const dialogue::NluData& nlu, const RecognizerOptions& options = {});
  ~Recognizer();
  Recognizer(const Recognizer&) = delete;
  Recognizer& operator=(const Recognizer&) = delete;

  // One utterance. Silence gives an empty transcript and no safety words.
  Transcript Transcribe(const Audio& audio);
  // The keyword spotter alone: the safety phrases it hears in `audio`, in order.
  std::vector<std::string> Spot(const Audio& audio);
  // The features of `audio` as the transcribing decoder computes them (speech::Adapt's input).
  [[nodiscard]] Features FeaturesOf(const Audio& audio);
  // The phrases the keyword spotter listens for.
  [[nodiscard]] const std::vector<std::string>& safety_phrases() const { return safety_; }

 private:
  // The audio with the noise floor added (a buffer of the recognizer's own), or the audio itself.
  const std::vector<std::int16_t>& WithFloor(const Audio& audio);
  [[nodiscard]] std::vector<std::string> SpottedIn(const std::string& hits) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int n_best_;
  std::vector<std::string> safety_;
};

}  // namespace rad::speech
