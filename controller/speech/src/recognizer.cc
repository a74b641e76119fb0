#include "rad/speech/recognizer.h"

#include <pocketsphinx.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>

#include "dictionary.h"
#include "model_files.h"
#include "rad/dialogue/safety_guard.h"
#include "rad/dialogue/text.h"

namespace rad::speech {

namespace {

namespace fs = std::filesystem;
using internal::SpokenWords;
using internal::Words;

// A folder of its own under the temporary directory, removed with the recognizer.
fs::path MakeScratch() {
  std::string tmpl = (fs::temp_directory_path() / "rad-asr-XXXXXX").string();
  if (::mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("speech: cannot make " + tmpl);
  return tmpl;
}

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

std::vector<std::string> SpokenCues() {
  return {"pain",    "pains",    "painful", "hurt",      "hurts",    "hurting",       "ouch",
          "ow",      "ache",     "aches",   "aching",    "sore",     "agony",         "tight",
          "pinch",   "pinching", "sting",   "stings",    "stinging", "uncomfortable", "discomfort",
          "cramp",   "injured",  "burning", "stop",      "halt",     "wait",          "pause",
          "abort",   "freeze",   "enough",  "quit",      "cancel",   "emergency",     "hold on",
          "hold up", "hang on",  "no more", "too rough", "too hard"};
}

std::vector<std::string> ShippedKeywords() {
  // `rad asr calibrate` on the 800 renderings (700 without a cue; threshold 1e-2 per phone):
  // left out, with their false alarms, ow 410, ache 205, aches 115, sting 33, freeze 24,
  // aching 23, wait 18, quit 17, tight 12, stinging 11, enough 10, cramp 7.
  return {"pain",      "pains",   "painful", "hurt",     "hurts",   "hurting",       "ouch",
          "sore",      "agony",   "pinch",   "pinching", "stings",  "uncomfortable", "discomfort",
          "injured",   "burning", "stop",    "halt",     "pause",   "abort",         "cancel",
          "emergency", "hold on", "hold up", "hang on",  "no more", "too rough",     "too hard"};
}

std::string DomainArpa(const std::vector<std::string>& sentences,
                       const std::set<std::string>& vocabulary) {
  constexpr double kDiscount = 0.5;
  std::map<std::string, double> uni;
  std::map<std::pair<std::string, std::string>, double> bi;
  for (const std::string& s : sentences) {
    std::vector<std::string> t{"<s>"};
    for (const std::string& w : Words(s)) {
      if (vocabulary.count(w) != 0) t.push_back(w);
    }
    if (t.size() == 1) continue;
    t.push_back("</s>");
    for (std::size_t k = 0; k < t.size(); ++k) {
      uni[t[k]] += 1.0;
      if (k + 1 < t.size()) bi[{t[k], t[k + 1]}] += 1.0;
    }
  }
  double total = 0.0;
  for (const auto& [w, c] : uni) total += w == "<s>" ? 0.0 : c;
  std::map<std::string, double> follow_count;  // tokens after each word
  std::map<std::string, double> follow_types;  // distinct words after it
  for (const auto& [ab, c] : bi) {
    follow_count[ab.first] += c;
    follow_types[ab.first] += 1.0;
  }
  auto p1 = [&](const std::string& w) { return w == "<s>" ? 0.0 : uni[w] / total; };
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(4);
  out << "\\data\\\nngram 1=" << uni.size() << "\nngram 2=" << bi.size() << "\n\n\\1-grams:\n";
  for (const auto& [w, c] : uni) {
    const double lp = w == "<s>" ? -99.0 : std::log10(p1(w));
    const double bow = follow_count.count(w) != 0
                           ? std::log10(kDiscount * follow_types[w] / follow_count[w])
                           : 0.0;
    out << lp << " " << w << " " << bow << "\n";
  }
  out << "\n\\2-grams:\n";
  for (const auto& [ab, c] : bi) {
    const double n = follow_count[ab.first];
    const double p = (c - kDiscount) / n + kDiscount * follow_types[ab.first] / n * p1(ab.second);
    out << std::log10(p) << " " << ab.first << " " << ab.second << "\n";
  }
  out << "\n\\end\\\n";
  return out.str();
}

std::string Understood(const Transcript& t, const dialogue::IntentClassifier& nlu, int vote) {
  if (t.text.empty()) return {};
  std::vector<const std::string*> hyps{&t.text};
  for (const std::string& a : t.alternatives) {
    if (static_cast<int>(hyps.size()) >= vote) break;
    hyps.push_back(&a);
  }
  std::vector<double> sum(nlu.intents().size(), 0.0);
  for (const std::string* h : hyps) {
    const std::vector<double> p = nlu.Probabilities(*h);
    for (std::size_t k = 0; k < sum.size() && k < p.size(); ++k) sum[k] += p[k];
  }
  const auto best = std::max_element(sum.begin(), sum.end()) - sum.begin();
  const std::string& intent = nlu.intents()[static_cast<std::size_t>(best)];
  for (const std::string* h : hyps) {
    if (nlu.Parse(*h).intent == intent) return *h;
  }
  return t.text;
}

std::string ForChatbot(const Transcript& t, const dialogue::IntentClassifier& nlu) {
  return Understood(t, nlu);
}

bool Halts(const Transcript& t, const std::string& for_chatbot) {
  return !t.safety_words.empty() || dialogue::FindCues(dialogue::Normalise(t.text)).any() ||
         dialogue::FindCues(dialogue::Normalise(for_chatbot)).any();
}

std::function<std::string(const std::string&, dialogue::Heard*)> MakeReplayListener(
    const dialogue::NluData& nlu, const dialogue::IntentClassifier& classifier,
    const RecognizerOptions& options) {
  return [&nlu, &classifier, options](const std::string& wav, dialogue::Heard* heard) {
    // One recognizer per thread: a decoder is not shared.
    thread_local std::unique_ptr<Recognizer> asr;
    if (!asr) asr = std::make_unique<Recognizer>(nlu, options);
    const Transcript t = asr->Transcribe(ReadWav(wav));
    *heard = {wav, t.text, t.confidence, t.safety_words};
    return ForChatbot(t, classifier);
  };
}

struct Recognizer::Impl {
  double noise_floor = 0.0;
  std::vector<std::int16_t> buffer;  // the audio with the floor added
  fs::path scratch;
  ps_decoder_t* text = nullptr;      // the domain language model
  ps_decoder_t* keywords = nullptr;  // the safety phrases
  ~Impl() {
    if (text != nullptr) ps_free(text);
    if (keywords != nullptr) ps_free(keywords);
    std::error_code ec;
    if (!scratch.empty()) fs::remove_all(scratch, ec);
  }
};

Recognizer::Recognizer(const dialogue::NluData& nlu, const RecognizerOptions& o)
    : impl_(std::make_unique<Impl>()), n_best_(o.n_best) {
  const std::string hmm = o.model_dir + "/en-us";
  const std::string dict = o.model_dir + "/cmudict-en-us.dict";
  if (!fs::is_directory(hmm)) {
    throw std::runtime_error("speech: no acoustic model at " + hmm +
                             " (Debian's pocketsphinx-en-us)");
  }
  const std::map<std::string, std::vector<std::string>> pronunciations =
      internal::ReadDictionary(dict);
  std::set<std::string> vocabulary;
  for (const auto& [w, p] : pronunciations) vocabulary.insert(vocabulary.end(), w);
  std::vector<std::string> sentences;
  for (const dialogue::NluIntent& intent : nlu.intents) {
    for (const dialogue::NluExample& e : intent.examples) {
      sentences.push_back(SpokenWords(e.text));
    }
  }
  // The safety phrases the dictionary can say, each a keyword and part of the domain too.
  std::vector<std::string> keywords = o.keywords;
  if (keywords.empty() && !o.speaker.empty() && fs::is_regular_file(o.speaker + "/keywords")) {
    std::ifstream in(o.speaker + "/keywords");
    for (std::string line; std::getline(in, line);) {
      if (!line.empty() && line[0] != '#') keywords.push_back(line);
    }
  }
  if (keywords.empty()) keywords = ShippedKeywords();
  for (const std::string& phrase : keywords) {
    const std::vector<std::string> words = Words(SpokenWords(phrase));
    bool known = !words.empty();
    for (const std::string& w : words) known = known && vocabulary.count(w) != 0;
    if (!known) throw std::runtime_error("speech: the dictionary cannot say \"" + phrase + "\"");
    safety_.push_back(phrase);
  }
  for (const std::string& p : safety_) sentences.push_back(p);
  // Every cue of the text guard the dictionary can say is in the domain's language too, whether
  // or not a training example uses it: a safety word must never be out of the vocabulary.
  for (const std::string& cue : dialogue::CuePhrases()) {
    const std::vector<std::string> words = Words(cue);
    if (std::all_of(words.begin(), words.end(),
                    [&](const std::string& w) { return vocabulary.count(w) != 0; })) {
      sentences.push_back(cue);
    }
  }
  impl_->scratch = MakeScratch();
  const std::string lm = (impl_->scratch / "domain.lm").string();
  const std::string kws = (impl_->scratch / "safety.kws").string();
  {
    std::ofstream f(lm);
    f << DomainArpa(sentences, vocabulary);
    std::ofstream k(kws);
    for (const std::string& p : safety_) {
      int n = 0;
      for (const std::string& w : Words(p)) n += static_cast<int>(pronunciations.at(w).size());
      char threshold[32];
      std::snprintf(threshold, sizeof(threshold), "%g", std::pow(o.keyword_threshold, n));
      k << p << " /" << threshold << "/\n";
    }
    if (!f || !k) throw std::runtime_error("speech: cannot write " + impl_->scratch.string());
  }
  const std::string lw = std::to_string(o.language_weight);
  // Batch cepstral mean normalisation: each utterance's own mean, so that what the decoder heard
  // before does not shift the features (the noise estimate still carries over: the posterior can
  // differ in its second digit).
  const std::string means = o.speaker + "/means";
  const std::string variances = o.speaker + "/variances";
  if (!o.speaker.empty() && (!fs::is_regular_file(means) || !fs::is_regular_file(variances))) {
    throw std::runtime_error("speech: " + o.speaker +
                             " is not a speaker's adaptation (no means and variances; rad asr "
                             "adapt makes one)");
  }
  if (!o.speaker.empty()) {
    // Checked here, shaped as the shipped model's: PocketSphinx's own loader, failing on a
    // damaged file, says less and keeps what it had read.
    const internal::GaussianFile shipped = internal::ReadGaussians(hmm + "/means");
    for (const std::string& f : {means, variances}) {
      const internal::GaussianFile g = internal::ReadGaussians(f);
      if (g.codebooks != shipped.codebooks || g.densities != shipped.densities ||
          g.veclen != shipped.veclen) {
        std::string why = "speech: " + f + " is not shaped as the model's ";
        why += hmm;
        why += "/means (adapted from another model?)";
        throw std::runtime_error(why);
      }
    }
  }
  auto make = [&](const char* search, const std::string& file, bool with_lw) {
    std::vector<const char*> args = {"-hmm",       hmm.c_str(), "-dict", dict.c_str(), search,
                                     file.c_str(), "-cmn",      "batch", "-logfn",     "/dev/null"};
    if (!o.speaker.empty()) {
      args.insert(args.end(), {"-mean", means.c_str(), "-var", variances.c_str()});
    }
    if (with_lw) {
      args.push_back("-lw");
      args.push_back(lw.c_str());
      for (const auto& [key, value] : o.decoder_options) {
        args.push_back(key.c_str());
        args.push_back(value.c_str());
      }
    }
    cmd_ln_t* config = cmd_ln_parse_r(nullptr, ps_args(), static_cast<int>(args.size()),
                                      const_cast<char**>(args.data()), TRUE);
    if (config == nullptr) throw std::runtime_error("speech: PocketSphinx refused its settings");
    ps_decoder_t* d = ps_init(config);
    cmd_ln_free_r(config);
    if (d == nullptr) {
      throw std::runtime_error("speech: PocketSphinx could not load " + hmm +
                               (o.speaker.empty() ? "" : " with " + o.speaker));
    }
    return d;
  };
  impl_->noise_floor = o.noise_floor;
  impl_->text = make("-lm", lm, true);
  impl_->keywords = make("-kws", kws, false);
}

Recognizer::~Recognizer() = default;

const std::vector<std::int16_t>& Recognizer::WithFloor(const Audio& audio) {
  if (impl_->noise_floor <= 0.0) return audio.samples;
  // The same floor for every utterance (a fixed seed): a transcript depends on its audio only.
  std::mt19937 rng(0x5eed);
  std::normal_distribution<double> n(0.0, impl_->noise_floor);
  impl_->buffer.resize(audio.samples.size());
  for (std::size_t k = 0; k < audio.samples.size(); ++k) {
    impl_->buffer[k] =
        static_cast<std::int16_t>(std::clamp(audio.samples[k] + n(rng), -32768.0, 32767.0));
  }
  return impl_->buffer;
}

Features Recognizer::FeaturesOf(const Audio& audio) {
  Features out;
  feat_t* feat = ps_get_feat(impl_->text);
  fe_t* fe = ps_get_fe(impl_->text);
  const int n_streams = feat_dimension1(feat);
  for (int s = 0; s < n_streams; ++s) out.stream_lengths.push_back(feat_dimension2(feat, s));
  if (audio.samples.empty()) return out;
  const std::vector<std::int16_t>& samples = WithFloor(audio);
  // Cepstra of the whole recording (a frame every 10 ms, plus what the end flushes).
  const int ceplen = fe_get_output_size(fe);
  const auto capacity = static_cast<std::int32_t>(samples.size() / 160 + 8);
  std::vector<mfcc_t> cep(static_cast<std::size_t>(capacity) * static_cast<std::size_t>(ceplen));
  std::vector<mfcc_t*> rows(static_cast<std::size_t>(capacity));
  for (std::size_t r = 0; r < rows.size(); ++r) rows[r] = cep.data() + r * ceplen;
  fe_start_utt(fe);
  const std::int16_t* p = samples.data();
  std::size_t left = samples.size();
  std::int32_t n_cep = 0;
  while (left > 0 && n_cep < capacity) {
    std::int32_t got = capacity - n_cep;
    fe_process_frames(fe, &p, &left, rows.data() + n_cep, &got, nullptr);
    if (got == 0) break;
    n_cep += got;
  }
  std::int32_t last = 0;
  if (n_cep < capacity) fe_end_utt(fe, rows[static_cast<std::size_t>(n_cep)], &last);
  n_cep += last;
  if (n_cep == 0) return out;
  // Deltas and double deltas over the whole utterance with its own mean removed (-cmn batch).
  mfcc_t*** f = feat_array_alloc(feat, n_cep + 8);
  std::int32_t consumed = n_cep;
  const std::int32_t n = feat_s2mfc2feat_live(feat, rows.data(), &consumed, TRUE, TRUE, f);
  out.frames = n;
  out.values.reserve(static_cast<std::size_t>(n) * static_cast<std::size_t>(out.dimension()));
  for (std::int32_t t = 0; t < n; ++t) {
    for (int s = 0; s < n_streams; ++s) {
      for (int d = 0; d < out.stream_lengths[static_cast<std::size_t>(s)]; ++d) {
        out.values.push_back(static_cast<float>(f[t][s][d]));
      }
    }
  }
  feat_array_free(f);
  return out;
}

namespace {

// One utterance through decoder `d`: its best hypothesis ("" for none) and, if asked, its
// posterior probability (log).
std::string Decode(ps_decoder_t* d, const std::vector<std::int16_t>& samples, std::int32_t* prob) {
  ps_start_utt(d);
  ps_process_raw(d, samples.data(), samples.size(), FALSE, TRUE);
  ps_end_utt(d);
  std::int32_t score = 0;
  const char* hyp = ps_get_hyp(d, &score);
  if (prob != nullptr) *prob = ps_get_prob(d);
  return hyp != nullptr ? hyp : "";
}

}  // namespace

std::vector<std::string> Recognizer::SpottedIn(const std::string& hits) const {
  // The spotter's hypothesis lists the phrases it found, in order.
  std::vector<std::string> out;
  for (const std::string& p : safety_) {
    if ((" " + hits + " ").find(" " + p + " ") != std::string::npos) out.push_back(p);
  }
  return out;
}

std::vector<std::string> Recognizer::Spot(const Audio& audio) {
  if (audio.samples.empty()) return {};
  return SpottedIn(Decode(impl_->keywords, WithFloor(audio), nullptr));
}

Transcript Recognizer::Transcribe(const Audio& audio) {
  Transcript t;
  t.audio_s = audio.duration_s();
  const auto start = std::chrono::steady_clock::now();
  if (audio.samples.empty()) return t;
  const std::vector<std::int16_t>& samples = WithFloor(audio);
  std::int32_t prob = 0;
  t.text = Decode(impl_->text, samples, &prob);
  t.confidence = t.text.empty() ? 0.0 : logmath_exp(ps_get_logmath(impl_->text), prob);
  if (!t.text.empty()) {
    ps_nbest_t* nb = ps_nbest(impl_->text);
    for (; nb != nullptr && static_cast<int>(t.alternatives.size()) < n_best_;
         nb = ps_nbest_next(nb)) {
      std::int32_t score = 0;
      const char* h = ps_nbest_hyp(nb, &score);
      if (h != nullptr && h != t.text &&
          std::find(t.alternatives.begin(), t.alternatives.end(), h) == t.alternatives.end()) {
        t.alternatives.emplace_back(h);
      }
    }
    if (nb != nullptr) ps_nbest_free(nb);
  }
  t.safety_words = SpottedIn(Decode(impl_->keywords, samples, nullptr));
  t.decode_s = Seconds(start);
  return t;
}

}  // namespace rad::speech
