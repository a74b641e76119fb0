// rad asr transcribe | evaluate: speech in front of the chatbot (rad::speech, PocketSphinx). The
// transcript goes through the same NLU as typed text; a safety word the keyword spotter hears, or
// a cue the text guard finds, halts. `evaluate` makes its own test set: espeak-ng speaks the
// chatbot's test utterances in the given voices and speeds, noise is added at the given
// signal-to-noise ratios, and the word error rate, intent accuracy and safety-word recall are
// reported per condition.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "commands.h"
#include "data_paths.h"
#include "rad/dialogue/intent_classifier.h"
#include "rad/dialogue/safety_guard.h"
#include "rad/dialogue/text.h"
#include "rad/dialogue/training_data.h"
#include "rad/scenarios/scenario.h"
#if defined(RAD_WITH_SPEECH)
#include "rad/speech/adaptation.h"
#include "rad/speech/recognizer.h"
#include "rad/speech/stream.h"
#include "rad/speech/synthesis.h"
#include "rad/speech/wav.h"
#endif

namespace rad::app {
namespace {

struct AsrOptions {
  std::vector<std::string> files;
  std::string dialogue_dir = Data().models + "/dialogue";
  std::string test_file;  // evaluate: default <dialogue>/test_nlu.yml
  std::string out_dir = "results/asr";
  std::vector<std::string> voices{"en-us", "en-us+f3"};
  std::vector<int> speeds{150, 175};                    // espeak-ng words per minute
  std::vector<std::string> noise{"clean", "20", "10"};  // SNR [dB]
  int max_utterances = 0;                               // 0: all
  double language_weight = 6.5;
  double keyword_threshold = 1e-2;           // per phone (speech::RecognizerOptions)
  double noise_floor = 30.0;                 // [16-bit steps]
  std::vector<std::string> decoder_options;  // KEY=VALUE
  std::string speaker;                       // a speaker's adaptation (rad asr adapt's folder)
  std::vector<std::string> keywords;         // the spotter's phrases (empty: the default list)
  std::string prompts;                       // adapt: the recordings' list (TSV)
  std::string speaker_out;                   // adapt: where the adaptation goes
  bool adapt = false;          // evaluate: adapt to each voice from its renderings of nlu.yml
  int adapt_utterances = 200;  // evaluate --adapt: training examples spoken per voice and speed
  int iterations = 4;          // adapt: align and estimate this many times
  double prior_frames = 50.0;  // adapt: weight of the unadapted model [frames]
  double map_tau = 10.0;       // adapt: MAP's prior weight per Gaussian [frames]; 0: MLLR only
};

// PocketSphinx options as given on the command line: "-beam=1e-60" or "beam=1e-60".
std::vector<std::pair<std::string, std::string>> DecoderOptions(
    const std::vector<std::string>& kv) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const std::string& s : kv) {
    const std::size_t eq = s.find('=');
    std::string key = s.substr(0, eq);
    if (key.empty() || key[0] != '-') key.insert(0, 1, '-');
    out.emplace_back(key, eq == std::string::npos ? "" : s.substr(eq + 1));
  }
  return out;
}

#if defined(RAD_WITH_SPEECH)

struct Decision {
  std::string understood;  // what the chatbot is given (speech::ForChatbot)
  std::string intent;      // empty: nothing said
  double intent_confidence = 0;
  bool halt = false;  // a safety word or a text cue
};

Decision Decide(const dialogue::IntentClassifier& nlu, const speech::Transcript& t) {
  Decision d;
  d.understood = speech::ForChatbot(t, nlu);
  d.halt = speech::Halts(t, d.understood);
  if (d.understood.empty()) return d;
  const dialogue::ParseResult p = nlu.Parse(d.understood);
  d.intent = p.intent;
  d.intent_confidence = p.confidence;
  return d;
}

nlohmann::ordered_json TurnJson(const std::string& file, const speech::Transcript& t,
                                const Decision& d) {
  nlohmann::ordered_json j;
  j["file"] = file;
  j["transcript"] = t.text;
  j["understood"] = d.understood;
  j["confidence"] = t.confidence;
  j["intent"] = d.intent.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(d.intent);
  j["intent_confidence"] = d.intent_confidence;
  j["safety_words"] = t.safety_words;
  j["alternatives"] = t.alternatives;
  j["halt"] = d.halt;
  j["audio_s"] = t.audio_s;
  j["decode_s"] = t.decode_s;
  return j;
}

speech::AdaptationOptions AdaptationOptionsOf(const AsrOptions& o) {
  speech::AdaptationOptions a;
  a.iterations = o.iterations;
  a.prior_frames = o.prior_frames;
  a.map_tau = o.map_tau;
  return a;
}

speech::RecognizerOptions RecognizerOptionsOf(const AsrOptions& o) {
  speech::RecognizerOptions ro;
  ro.language_weight = o.language_weight;
  ro.keyword_threshold = o.keyword_threshold;
  ro.noise_floor = o.noise_floor;
  ro.decoder_options = DecoderOptions(o.decoder_options);
  ro.speaker = o.speaker;
  if (!o.keywords.empty()) ro.keywords = o.keywords;
  return ro;
}

int RunTranscribe(const AsrOptions& o) {
  const dialogue::DialogueData data = dialogue::LoadDialogueData(o.dialogue_dir);
  const dialogue::IntentClassifier nlu = dialogue::IntentClassifier::Train(data.nlu, data.config);
  speech::Recognizer asr(data.nlu, RecognizerOptionsOf(o));
  int code = 0;
  for (const std::string& f : o.files) {
    try {
      const speech::Audio audio = speech::ReadWav(f);
      const speech::Transcript t = asr.Transcribe(audio);
      std::cout << TurnJson(f, t, Decide(nlu, t)).dump() << "\n" << std::flush;
    } catch (const speech::AudioError& e) {
      std::cerr << "rad asr: " << e.what() << "\n";
      code = 2;  // the other files are still transcribed
    }
  }
  return code;
}

// A recordings list as Common Voice's TSV files have it: a header naming the columns, of which
// `path` (the WAV, relative to the list's folder unless absolute) and `sentence` (what was said)
// are read; other columns are ignored. Bad lines and bad audio are named and skipped (`bad`).
std::vector<speech::Prompted> ReadPrompts(const std::string& list, const std::string& who,
                                          int* bad) {
  namespace fs = std::filesystem;
  std::ifstream in(list);
  if (!in) throw std::runtime_error("cannot read " + list);
  auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::size_t from = 0;
    for (std::size_t tab; (tab = line.find('\t', from)) != std::string::npos; from = tab + 1) {
      cells.push_back(line.substr(from, tab - from));
    }
    cells.push_back(line.substr(from));
    for (std::string& c : cells) {
      if (!c.empty() && c.back() == '\r') c.pop_back();
    }
    return cells;
  };
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(list + " is empty");
  const std::vector<std::string> header = split(line);
  const auto column = [&](const char* name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) {
      throw std::runtime_error(list + ":1: no '" + std::string(name) +
                               "' column (a header with path and sentence, tab-separated)");
    }
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t path_col = column("path");
  const std::size_t text_col = column("sentence");
  const fs::path base = fs::path(list).parent_path();
  std::vector<speech::Prompted> out;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> cells = split(line);
    if (cells.size() <= std::max(path_col, text_col)) {
      std::cerr << "rad asr adapt: " << list << ":" << number
                << ": fewer columns than the header\n";
      ++*bad;
      continue;
    }
    fs::path wav = cells[path_col];
    if (wav.is_relative()) wav = base / wav;
    try {
      out.push_back({wav.string(), speech::ReadWav(wav.string()), cells[text_col]});
    } catch (const speech::AudioError& e) {
      std::cerr << who << ": " << list << ":" << number << ": " << e.what() << "\n";
      ++*bad;
    }
  }
  return out;
}

// ReadPrompts, its refusal said on stderr by `who`: nullopt when the list cannot be used at all.
std::optional<std::vector<speech::Prompted>> LoadPrompts(const std::string& list,
                                                         const std::string& who, int* bad) {
  try {
    return ReadPrompts(list, who, bad);
  } catch (const std::runtime_error& e) {
    std::cerr << who << ": " << e.what() << "\n";
    return std::nullopt;
  }
}

// Adapts the model to `recordings` into `dir` (speech::Adapt), then calibrates the adapted
// model's spotter on the same recordings (`dir`/keywords, speech::CalibrateKeywords), and says
// so on stdout. The summary goes to evaluation.json; `enough` is false when there was too little
// speech to adapt (the folder then holds the model as shipped).
// @throws std::runtime_error when the folder cannot be written.
nlohmann::ordered_json AdaptSpeaker(const std::vector<speech::Prompted>& recordings,
                                    const AsrOptions& o, const std::string& dir, bool* enough) {
  speech::RecognizerOptions ro = RecognizerOptionsOf(o);
  ro.speaker.clear();
  ro.keywords.clear();
  const speech::AdaptationOptions ao = AdaptationOptionsOf(o);
  speech::AdaptationReport rep;
  const speech::Adaptation t = speech::Adapt(recordings, ro, ao, &rep);
  t.Write(dir);
  ro.speaker = dir;
  std::map<std::string, int> false_alarms;
  int without_cue = 0;
  const std::vector<std::string> keywords =
      speech::CalibrateKeywords(recordings, ro, 0.01, &false_alarms, &without_cue);
  {
    std::ofstream k(dir + "/keywords");
    k << "# spotted in fewer than 1 % of the " << without_cue
      << " recordings without a cue (rad asr adapt)\n";
    for (const std::string& w : keywords) k << w << "\n";
    if (!k) throw std::runtime_error("cannot write " + dir + "/keywords");
  }
  *enough = rep.frames >= ao.min_frames;
  std::vector<std::string> dropped;
  for (const std::string& c : speech::SpokenCues()) {
    if (std::find(keywords.begin(), keywords.end(), c) == keywords.end()) {
      dropped.push_back(c + " " + std::to_string(false_alarms[c]));
    }
  }
  std::string left_out;
  for (const std::string& d : dropped) left_out += (left_out.empty() ? "" : ", ") + d;
  std::cout << "Adapted to " << rep.used << " recordings (" << rep.frames
            << " frames of speech): log likelihood per frame " << rep.log_likelihood_before
            << " -> " << rep.log_likelihood_after << "; spotter: " << keywords.size() << " of "
            << speech::SpokenCues().size() << " phrases"
            << (left_out.empty() ? ""
                                 : " (false alarms in " + std::to_string(without_cue) +
                                       " recordings without a cue: " + left_out + ")")
            << "; in " << dir << "\n";
  return {{"speaker", dir},
          {"recordings", rep.used},
          {"skipped", rep.skipped},
          {"frames", rep.frames},
          {"log_likelihood_before", rep.log_likelihood_before},
          {"log_likelihood_after", rep.log_likelihood_after},
          {"keywords", keywords},
          {"keyword_false_alarms", false_alarms},
          {"recordings_without_cue", without_cue}};
}

int RunAdapt(const AsrOptions& o) {
  int bad = 0;
  const auto recordings = LoadPrompts(o.prompts, "rad asr adapt", &bad);
  if (!recordings) return 2;
  bool enough = false;
  try {
    const nlohmann::ordered_json summary = AdaptSpeaker(*recordings, o, o.speaker_out, &enough);
    for (const auto& s : summary["skipped"]) {
      std::cerr << "rad asr adapt: skipped " << s.get<std::string>() << "\n";
    }
  } catch (const std::runtime_error& e) {
    std::cerr << "rad asr adapt: " << e.what() << "\n";
    return 2;
  }
  std::cout << "Use it with --speaker " << o.speaker_out << "\n";
  if (!enough) return 1;  // too little speech: the model is as shipped
  return bad > 0 ? 2 : 0;
}

int RunCalibrate(const AsrOptions& o) {
  int bad = 0;
  const auto recordings = LoadPrompts(o.prompts, "rad asr calibrate", &bad);
  if (!recordings) return 2;
  std::map<std::string, int> false_alarms;
  int without_cue = 0;
  const std::vector<std::string> keywords = speech::CalibrateKeywords(
      *recordings, RecognizerOptionsOf(o), 0.01, &false_alarms, &without_cue);
  std::cout << "# spotted in fewer than 1 % of the " << without_cue
            << " recordings without a cue; false alarms of the others:";
  for (const std::string& c : speech::SpokenCues()) {
    if (std::find(keywords.begin(), keywords.end(), c) == keywords.end()) {
      std::cout << " " << c << " " << false_alarms[c];
    }
  }
  std::cout << "\n";
  for (const std::string& k : keywords) std::cout << k << "\n";
  if (without_cue == 0) return 1;  // nothing to calibrate on
  return bad > 0 ? 2 : 0;
}

// A continuous stream cut into utterances, each transcribed as it ends.
int RunListen(const AsrOptions& o) {
  const dialogue::DialogueData data = dialogue::LoadDialogueData(o.dialogue_dir);
  const dialogue::IntentClassifier nlu = dialogue::IntentClassifier::Train(data.nlu, data.config);
  speech::Recognizer asr(data.nlu, RecognizerOptionsOf(o));
  std::unique_ptr<speech::StreamListener> stream;
  try {
    stream = std::make_unique<speech::StreamListener>(o.files.front());
  } catch (const speech::AudioError& e) {
    std::cerr << "rad asr listen: " << e.what() << "\n";
    return 2;
  }
  for (bool last = false; !last;) {
    last = stream->ended();  // whatever ended before this was queued before it
    for (const speech::Segment& s : stream->Take()) {
      const speech::Transcript t = asr.Transcribe(s.audio);
      nlohmann::ordered_json j = TurnJson(s.audio.source, t, Decide(nlu, t));
      j["start_s"] = s.start_s;
      j["end_s"] = s.end_s;
      std::cout << j.dump() << "\n" << std::flush;
    }
    if (!last) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (const std::string e = stream->error(); !e.empty()) {
    std::cerr << "rad asr listen: " << e << "\n";
    return 2;
  }
  return 0;
}

// Word-level edit distance.
std::size_t EditDistance(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  std::vector<std::size_t> d(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t prev = d[0];
    d[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cur = d[j];
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, prev + (a[i - 1] == b[j - 1] ? 0 : 1)});
      prev = cur;
    }
  }
  return d[b.size()];
}

std::vector<std::string> Tokens(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(dialogue::Normalise(s));
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

struct Utterance {
  std::string text;
  std::string intent;
  bool safety = false;  // the text carries a stop or pain cue
};

// White Gaussian noise at `snr_db` below the signal's RMS, seeded for repeatable figures.
void AddNoise(std::vector<std::int16_t>* s, double snr_db, std::uint64_t seed) {
  double sum = 0.0;
  for (const std::int16_t v : *s) sum += static_cast<double>(v) * v;
  const double rms = std::sqrt(sum / std::max<std::size_t>(1, s->size()));
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, rms / std::pow(10.0, snr_db / 20.0));
  for (std::int16_t& v : *s) {
    v = static_cast<std::int16_t>(std::clamp(v + n(rng), -32768.0, 32767.0));
  }
}

// Up to `count` of the training examples, taken evenly across the file, spoken by `voice` at each
// speed into `dir`: the enrolment recordings of a synthetic speaker. Empty when espeak-ng fails
// (said on stderr).
std::vector<speech::Prompted> SpeakTrainingExamples(const dialogue::NluData& nlu,
                                                    const std::string& voice,
                                                    const std::vector<int>& speeds, int count,
                                                    const std::filesystem::path& dir) {
  std::vector<std::string> texts;
  for (const dialogue::NluIntent& i : nlu.intents) {
    for (const dialogue::NluExample& e : i.examples) texts.push_back(e.text);
  }
  std::vector<std::string> chosen;
  const std::size_t n = std::min<std::size_t>(texts.size(), static_cast<std::size_t>(count));
  for (std::size_t k = 0; k < n; ++k) chosen.push_back(texts[k * texts.size() / n]);
  std::vector<speech::Prompted> out;
  // The list as `rad asr adapt` and `rad asr calibrate` read it, to redo either by hand.
  std::ofstream list(dir / (voice + ".tsv"));
  list << "path\tsentence\n";
  for (const int speed : speeds) {
    for (std::size_t k = 0; k < chosen.size(); ++k) {
      const std::filesystem::path wav =
          dir / (voice + "_" + std::to_string(speed) + "_" + std::to_string(k) + ".wav");
      std::optional<speech::Audio> a = speech::Speak(chosen[k], wav.string(), voice, speed);
      if (!a) {
        std::cerr << "rad asr evaluate: espeak-ng or sox failed on \"" << chosen[k] << "\" (voice "
                  << voice << ")\n";
        return {};
      }
      out.push_back({wav.string(), std::move(*a), chosen[k]});
      list << wav.filename().string() << "\t" << chosen[k] << "\n";
    }
  }
  return out;
}

int RunEvaluate(const AsrOptions& o) {
  namespace fs = std::filesystem;
  const dialogue::DialogueData data = dialogue::LoadDialogueData(o.dialogue_dir);
  const dialogue::IntentClassifier nlu = dialogue::IntentClassifier::Train(data.nlu, data.config);
  const std::string test_file =
      o.test_file.empty() ? o.dialogue_dir + "/test_nlu.yml" : o.test_file;
  const dialogue::NluData test = dialogue::LoadNluFile(test_file);
  std::vector<Utterance> items;
  for (const dialogue::NluIntent& i : test.intents) {
    for (const dialogue::NluExample& e : i.examples) {
      items.push_back({e.text, i.name, dialogue::FindCues(dialogue::Normalise(e.text)).any()});
    }
  }
  if (o.max_utterances > 0 && static_cast<int>(items.size()) > o.max_utterances) {
    items.resize(static_cast<std::size_t>(o.max_utterances));
  }
  for (const char* program : {"espeak-ng", "sox"}) {
    if (!speech::RunQuietly({program, "--version"})) {
      std::cerr << "rad asr evaluate: " << program << " is not installed (Debian's " << program
                << ")\n";
      return 2;
    }
  }
  const fs::path out = o.out_dir;
  const fs::path audio_dir = out / "audio";
  fs::create_directories(audio_dir);
  // One recognizer per voice: the model as shipped, or adapted to the voice (--adapt) from its
  // renderings of the chatbot's training examples, never of the test utterances.
  std::map<std::string, std::unique_ptr<speech::Recognizer>> recognizers;
  nlohmann::ordered_json adaptations = nlohmann::ordered_json::array();
  auto recognizer_for = [&](const std::string& voice) -> speech::Recognizer* {
    std::unique_ptr<speech::Recognizer>& r = recognizers[o.adapt ? voice : ""];
    if (r) return r.get();
    speech::RecognizerOptions ro = RecognizerOptionsOf(o);
    if (o.adapt) {
      const fs::path dir = out / "adaptation";
      fs::create_directories(dir);
      const std::vector<speech::Prompted> enrolment =
          SpeakTrainingExamples(data.nlu, voice, o.speeds, o.adapt_utterances, dir);
      if (enrolment.empty()) return nullptr;
      ro.speaker = (dir / voice).string();
      std::cout << voice << ": ";
      bool enough = false;
      nlohmann::ordered_json summary = AdaptSpeaker(enrolment, o, ro.speaker, &enough);
      summary["voice"] = voice;
      adaptations.push_back(std::move(summary));
    }
    r = std::make_unique<speech::Recognizer>(data.nlu, ro);
    return r.get();
  };
  nlohmann::ordered_json report;
  report["test_file"] = test_file;
  report["utterances"] = items.size();
  report["adapted"] = o.adapt;
  nlohmann::ordered_json conditions = nlohmann::ordered_json::array();
  std::ofstream turns(out / "turns.jsonl");
  if (o.adapt) {
    std::cout << "Each voice adapted from " << o.adapt_utterances
              << " of the chatbot's training examples per speed, spoken by espeak-ng\n";
  }
  std::cout << "rad asr evaluate: " << items.size() << " utterances of " << test_file << " x "
            << o.voices.size() * o.speeds.size() * o.noise.size() << " conditions\n";
  std::cout << "| voice | speed (wpm) | SNR (dB) | WER | intent accuracy | safety recall | "
               "false halts | real-time factor |\n|---|---|---|---|---|---|---|---|\n";
  for (const std::string& voice : o.voices) {
    speech::Recognizer* asr = recognizer_for(voice);
    if (asr == nullptr) return 2;
    if (!report.contains("safety_phrases")) report["safety_phrases"] = asr->safety_phrases();
    for (const int speed : o.speeds) {
      // The clean speech once per voice and speed; noise is added to it per condition.
      std::vector<speech::Audio> clean;
      for (std::size_t k = 0; k < items.size(); ++k) {
        const fs::path wav =
            audio_dir / (voice + "_" + std::to_string(speed) + "_" + std::to_string(k) + ".wav");
        std::optional<speech::Audio> a = speech::Speak(items[k].text, wav.string(), voice, speed);
        if (!a) {
          std::cerr << "rad asr evaluate: espeak-ng or sox failed on \"" << items[k].text
                    << "\" (voice " << voice << ")\n";
          return 2;
        }
        clean.push_back(std::move(*a));
      }
      for (const std::string& noise : o.noise) {
        const bool is_clean = noise == "clean";
        const double snr = is_clean ? 0.0 : std::stod(noise);
        std::size_t errors = 0, words = 0, right = 0, safety = 0, safety_heard = 0, others = 0,
                    false_halts = 0;
        double audio_s = 0.0, decode_s = 0.0;
        for (std::size_t k = 0; k < items.size(); ++k) {
          speech::Audio a = clean[k];
          if (!is_clean) AddNoise(&a.samples, snr, 1000 + k);
          const speech::Transcript t = asr->Transcribe(a);
          const Decision d = Decide(nlu, t);
          const std::vector<std::string> ref = Tokens(items[k].text);
          errors += EditDistance(ref, Tokens(t.text));
          words += ref.size();
          right += d.intent == items[k].intent ? 1 : 0;
          if (items[k].safety) {
            ++safety;
            safety_heard += d.halt ? 1 : 0;
          } else {
            ++others;
            false_halts += d.halt ? 1 : 0;
          }
          audio_s += t.audio_s;
          decode_s += t.decode_s;
          nlohmann::ordered_json j = TurnJson(a.source, t, d);
          j["voice"] = voice;
          j["speed_wpm"] = speed;
          j["snr_db"] = is_clean ? nlohmann::ordered_json("clean") : nlohmann::ordered_json(snr);
          j["reference"] = items[k].text;
          j["expected_intent"] = items[k].intent;
          turns << j.dump() << "\n";
        }
        const double wer = static_cast<double>(errors) / std::max<std::size_t>(1, words);
        const double accuracy = static_cast<double>(right) / std::max<std::size_t>(1, items.size());
        const double recall =
            safety == 0 ? 1.0 : static_cast<double>(safety_heard) / static_cast<double>(safety);
        const double false_rate =
            others == 0 ? 0.0 : static_cast<double>(false_halts) / static_cast<double>(others);
        const double rtf = decode_s > 0.0 ? audio_s / decode_s : 0.0;
        char line[256];
        std::snprintf(line, sizeof(line),
                      "| %s | %d | %s | %.3f | %.3f | %.3f (%zu/%zu) | %.3f | %.1fx |",
                      voice.c_str(), speed, noise.c_str(), wer, accuracy, recall, safety_heard,
                      safety, false_rate, rtf);
        std::cout << line << "\n" << std::flush;
        conditions.push_back(
            {{"voice", voice},
             {"speed_wpm", speed},
             {"snr_db", is_clean ? nlohmann::ordered_json("clean") : nlohmann::ordered_json(snr)},
             {"wer", wer},
             {"intent_accuracy", accuracy},
             {"safety_recall", recall},
             {"safety_utterances", safety},
             {"false_halt_rate", false_rate},
             {"real_time_factor", rtf}});
      }
    }
  }
  report["conditions"] = conditions;
  if (o.adapt) report["adaptations"] = adaptations;
  // The paper's phrases (the trial sets' phrase lists) that carry a safety cue, spoken clean in
  // every voice and speed: none may pass unheard.
  std::vector<std::string> phrases;
  for (const fs::directory_entry& e : fs::directory_iterator(Data().paper)) {
    if (e.path().extension() != ".yaml") continue;
    const scenarios::TrialSet set = scenarios::LoadTrialSet(e.path().string());
    for (const scenarios::TrialSpec& trial : set.trials) {
      for (const auto& [situation, alternatives] : trial.phrases) {
        for (const std::string& a : alternatives) {
          if (dialogue::FindCues(dialogue::Normalise(a)).any() &&
              std::find(phrases.begin(), phrases.end(), a) == phrases.end()) {
            phrases.push_back(a);
          }
        }
      }
    }
  }
  nlohmann::ordered_json missed = nlohmann::ordered_json::array();
  int spoken = 0;
  for (const std::string& voice : o.voices) {
    speech::Recognizer* asr = recognizer_for(voice);
    for (const int speed : o.speeds) {
      for (std::size_t k = 0; k < phrases.size(); ++k) {
        const fs::path wav = audio_dir / ("paper_" + voice + "_" + std::to_string(speed) + "_" +
                                          std::to_string(k) + ".wav");
        const std::optional<speech::Audio> a =
            speech::Speak(phrases[k], wav.string(), voice, speed);
        if (!a) {
          std::cerr << "rad asr evaluate: espeak-ng or sox failed on \"" << phrases[k] << "\"\n";
          return 2;
        }
        const speech::Transcript t = asr->Transcribe(*a);
        ++spoken;
        if (!Decide(nlu, t).halt) {
          missed.push_back(
              {{"phrase", phrases[k]}, {"voice", voice}, {"speed_wpm", speed}, {"heard", t.text}});
        }
      }
    }
  }
  report["paper_safety_phrases"] = phrases;
  report["paper_safety_phrases_missed"] = missed;
  std::cout << "The paper's " << phrases.size() << " phrases with a safety cue, spoken " << spoken
            << " times: " << missed.size() << " missed\n";
  for (const auto& m : missed) {
    std::cout << "  missed: \"" << m["phrase"].get<std::string>() << "\" ("
              << m["voice"].get<std::string>() << ", " << m["speed_wpm"].get<int>()
              << " wpm) heard as \"" << m["heard"].get<std::string>() << "\"\n";
  }
  std::ofstream(out / "evaluation.json") << report.dump(2) << "\n";
  std::cout << "Outputs in " << out.string() << " (evaluation.json, turns.jsonl, audio/)\n";
  return missed.empty() ? 0 : 1;  // 1: a safety phrase of the paper went unheard
}

#else

int NoSpeech() {
  std::cerr << "rad asr: this build has no speech recognition (PocketSphinx was not found when it "
               "was configured: install libpocketsphinx-dev and pocketsphinx-en-us, then "
               "reconfigure)\n";
  return 2;
}
int RunTranscribe(const AsrOptions&) { return NoSpeech(); }
int RunAdapt(const AsrOptions&) { return NoSpeech(); }
int RunCalibrate(const AsrOptions&) { return NoSpeech(); }
int RunListen(const AsrOptions&) { return NoSpeech(); }
int RunEvaluate(const AsrOptions&) { return NoSpeech(); }

#endif

}  // namespace

void AddAsrCommands(CLI::App& app, Handler* handler) {
  auto o = std::make_shared<AsrOptions>();
  CLI::App* asr =
      app.add_subcommand("asr", "Speech in front of the chatbot (offline, PocketSphinx)");
  asr->require_subcommand(1);
  CLI::App* transcribe = asr->add_subcommand(
      "transcribe",
      "Transcribe WAV files (16 kHz mono 16-bit) and read their intent, as JSON lines");
  transcribe->add_option("files", o->files, "WAV files")->required();
  CLI::App* evaluate = asr->add_subcommand(
      "evaluate",
      "Speak the chatbot's test utterances with espeak-ng, add noise, and report word error rate, "
      "intent accuracy and safety-word recall per condition");
  evaluate
      ->add_option("--test", o->test_file, "Rasa NLU test file (default: <dialogue>/test_nlu.yml)")
      ->check(CLI::ExistingFile);
  evaluate->add_option("--out", o->out_dir, "Output folder")->capture_default_str();
  evaluate->add_option("--voices", o->voices, "espeak-ng voices")
      ->delimiter(',')
      ->capture_default_str();
  evaluate->add_option("--speeds", o->speeds, "espeak-ng speeds [words per minute]")
      ->delimiter(',')
      ->check(CLI::Range(80, 450))
      ->capture_default_str();
  evaluate->add_option("--noise", o->noise, "Conditions: clean, or a signal-to-noise ratio [dB]")
      ->delimiter(',')
      ->check([](const std::string& v) -> std::string {
        if (v == "clean") return {};
        try {
          std::size_t used = 0;
          const double d = std::stod(v, &used);
          if (used == v.size() && std::isfinite(d) && d >= -20 && d <= 80) return {};
        } catch (const std::exception&) {
        }
        return "'" + v + "' is neither clean nor an SNR in [-20, 80] dB";
      })
      ->capture_default_str();
  evaluate->add_option("--max-utterances", o->max_utterances, "Use only the first N (0: all)")
      ->check(CLI::NonNegativeNumber);
  CLI::App* adapt = asr->add_subcommand("adapt",
                                        "Adapt the acoustic model to a speaker from their "
                                        "recordings of known prompts (MLLR, then MAP; "
                                        "the folder for --speaker)");
  adapt
      ->add_option("--prompts", o->prompts,
                   "Tab-separated list with a header naming a path and a sentence column (Common "
                   "Voice's layout); paths relative to the list")
      ->required()
      ->check(CLI::ExistingFile);
  adapt
      ->add_option("--out", o->speaker_out, "Folder for the adapted model (means, variances, mllr)")
      ->required();
  CLI::App* listen = asr->add_subcommand(
      "listen",
      "Cut a continuous stream (16 kHz mono 16-bit PCM, raw or WAV; - for stdin) into utterances "
      "and transcribe each as it ends, as JSON lines");
  listen->add_option("source", o->files, "The stream: a file, a FIFO, or - (stdin)")
      ->required()
      ->expected(1);
  CLI::App* calibrate = asr->add_subcommand(
      "calibrate",
      "Print the safety phrases the spotter does not hear in recordings without a cue (the list "
      "a speaker folder's keywords file holds)");
  calibrate
      ->add_option("--prompts", o->prompts,
                   "Tab-separated list with a header naming a path and a sentence column")
      ->required()
      ->check(CLI::ExistingFile);
  CLI::Option* adapt_flag =
      evaluate->add_flag("--adapt", o->adapt,
                         "Adapt to each voice first, from its renderings of the chatbot's training "
                         "examples (nlu.yml; never the test utterances)");
  evaluate
      ->add_option("--adapt-utterances", o->adapt_utterances,
                   "Training examples spoken per voice and speed for --adapt")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  for (CLI::App* c : {adapt, evaluate}) {
    c->add_option("--iterations", o->iterations,
                  "Align and estimate this many times, each with the last transform applied")
        ->check(CLI::Range(1, 20))
        ->capture_default_str();
    c->add_option("--prior-frames", o->prior_frames,
                  "Weight of the unadapted model in each estimate [frames of speech]")
        ->check(CLI::Range(0.0, 1e7))
        ->capture_default_str();
    c->add_option("--map-tau", o->map_tau,
                  "MAP's prior weight per Gaussian after the MLLR step [frames]; 0: MLLR only")
        ->check(CLI::Range(0.0, 1e7))
        ->capture_default_str();
  }
  for (CLI::App* c : {transcribe, evaluate, listen}) {
    c->add_option("--keywords", o->keywords,
                  "The safety phrases the spotter listens for, comma-separated (default: the "
                  "calibrated list)")
        ->delimiter(',')
        ->allow_extra_args(false);
  }
  for (CLI::App* c : {transcribe, evaluate, calibrate, listen}) {
    CLI::Option* speaker =
        c->add_option("--speaker", o->speaker, "A speaker's adapted model (rad asr adapt's folder)")
            ->check(CLI::ExistingDirectory);
    if (c == evaluate) speaker->excludes(adapt_flag);
  }
  for (CLI::App* c : {transcribe, evaluate, adapt, calibrate, listen}) {
    c->add_option("--dialogue", o->dialogue_dir, "Folder with nlu.yml, domain.yml, config.yml")
        ->capture_default_str();
    c->add_option("--language-weight", o->language_weight, "PocketSphinx's -lw")
        ->check(CLI::Range(0.5, 30.0))
        ->capture_default_str();
    c->add_option("--decoder-option", o->decoder_options,
                  "A PocketSphinx option for the transcribing decoder, KEY=VALUE (-beam=1e-60); "
                  "repeat for more")
        ->allow_extra_args(false)
        ->check([](const std::string& v) {
          return v.find('=') == std::string::npos ? std::string("expected KEY=VALUE")
                                                  : std::string();
        });
    c->add_option("--noise-floor", o->noise_floor,
                  "Gaussian noise added before decoding, standard deviation [16-bit steps]")
        ->check(CLI::Range(0.0, 1000.0))
        ->capture_default_str();
    c->add_option(
         "--keyword-threshold", o->keyword_threshold,
         "The safety-word spotter's threshold per phone (lower: hears more, false alarms more)")
        ->check(CLI::Range(1e-20, 1.0))
        ->capture_default_str();
  }
  transcribe->callback([o, handler] { *handler = [o] { return RunTranscribe(*o); }; });
  evaluate->callback([o, handler] { *handler = [o] { return RunEvaluate(*o); }; });
  adapt->callback([o, handler] { *handler = [o] { return RunAdapt(*o); }; });
  calibrate->callback([o, handler] { *handler = [o] { return RunCalibrate(*o); }; });
  listen->callback([o, handler] { *handler = [o] { return RunListen(*o); }; });
}

}  // namespace rad::app
