// Speaker adaptation: the acoustic model's Gaussians moved toward a speaker's own recordings of
// known prompts, so that the en-us model, trained on other voices, hears this one better. First a
// global MLLR transform of the means and a diagonal scale of the variances (Leggetter and
// Woodland's maximum likelihood estimate for diagonal covariances, solved row by row), then a MAP
// update of each mean the recordings saw enough of (Gauvain and Lee), as CMU Sphinx's own
// adaptation recipe does. The recordings are aligned to their prompts' phones with the model
// itself (Viterbi over the dictionary's pronunciations), each frame's Gaussians weighted by their
// posterior; the MLLR step is repeated (four times by default), each time aligned with the last
// transform applied.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "rad/speech/recognizer.h"
#include "rad/speech/wav.h"

namespace rad::speech {

// One enrolment recording and what was said in it.
struct Prompted {
  std::string name;  // for messages (the file)
  Audio audio;
  std::string text;
};

// A transform per feature stream: mean' = A mean + b, variance' = h variance (elementwise).
struct Mllr {
  std::vector<std::vector<double>> a;  // per stream, row-major veclen x veclen
  std::vector<std::vector<double>> b;  // per stream, veclen
  std::vector<std::vector<double>> h;  // per stream, veclen
  // PocketSphinx's text format: classes (1), streams, each stream's length, then per stream A's
  // rows, b and h.
  [[nodiscard]] std::string Text() const;
  // @throws std::runtime_error naming `path` when it cannot be written.
  void Write(const std::string& path) const;
};

// The adapted model: PocketSphinx loads it with -mean and -var in place of the shipped files.
struct Adaptation {
  Mllr mllr;  // the global step alone (PocketSphinx's -mllr), kept for inspection and other tools
  int codebooks = 0;
  int densities = 0;
  std::vector<int> veclen;
  std::vector<float> means;      // codebook, stream, density, dimension
  std::vector<float> variances;  // the same order
  // `dir`/means and `dir`/variances (Sphinx's binary Gaussian files) and `dir`/mllr; the folder
  // is made if missing. @throws std::runtime_error naming what cannot be written.
  void Write(const std::string& dir) const;
};

struct AdaptationReport {
  int used = 0;                      // recordings aligned and counted
  std::vector<std::string> skipped;  // "name: why" for the others
  long frames = 0;                   // speech frames counted (silence left out)
  double log_likelihood_before = 0;  // per frame, aligned, the model as shipped [nats]
  double log_likelihood_after = 0;   // per frame, aligned, the adapted model [nats]
};

struct AdaptationOptions {
  int iterations = 4;           // align, estimate; again with the transform applied
  bool adapt_variances = true;  // also estimate h (else h = 1)
  // Frames of speech below which the identity is kept: 13 x 14 unknowns per stream need data.
  long min_frames = 500;
  // Weight of the identity transform in each row's estimate, as frames' worth of evidence: a few
  // recordings then move the model only as far as they show.
  double prior_frames = 50.0;
  // MAP's prior weight per Gaussian [frames]: a mean moves to its data's mean in proportion to
  // the frames it explains over this plus them; 0 keeps the MLLR step alone.
  double map_tau = 10.0;
};

// Adapts the recognizer's acoustic model (`options`: model_dir and the noise floor;
// `options.speaker` must be empty) to `recordings`. A recording whose prompt has a word the
// dictionary cannot say, or that is too short for its phones, is skipped and named in the report.
// With too little speech the model is returned as shipped (the report says so).
// @throws std::runtime_error naming a missing or malformed model file.
Adaptation Adapt(const std::vector<Prompted>& recordings, const RecognizerOptions& options,
                 const AdaptationOptions& adaptation = {}, AdaptationReport* report = nullptr);

// Of SpokenCues(), the phrases the spotter of `options`' model (as shipped, or options.speaker's)
// hears in fewer than `max_false_alarm_rate` of the recordings whose prompt has no cue of the
// text guard: the ones it can be trusted with on its own. Empty when no recording is without a
// cue. `false_alarms`, if given, receives each phrase's count and `without_cue` the number of
// such recordings.
std::vector<std::string> CalibrateKeywords(const std::vector<Prompted>& recordings,
                                           RecognizerOptions options,
                                           double max_false_alarm_rate = 0.01,
                                           std::map<std::string, int>* false_alarms = nullptr,
                                           int* without_cue = nullptr);

}  // namespace rad::speech
