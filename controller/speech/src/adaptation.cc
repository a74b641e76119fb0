#include "rad/speech/adaptation.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "dictionary.h"
#include "model_files.h"
#include "rad/dialogue/safety_guard.h"
#include "rad/dialogue/text.h"

namespace rad::speech {

namespace {

using internal::GaussianFile;
using internal::ReadGaussians;
using internal::ReadPhones;
using internal::WriteGaussians;

constexpr double kVarianceFloor = 1e-4;  // PocketSphinx's -varfloor

// Element (i, j) of a row-major l x l matrix.
std::size_t At(int i, int j, int l) {
  return static_cast<std::size_t>(i) * static_cast<std::size_t>(l) + static_cast<std::size_t>(j);
}

// The model's Gaussians, with what each log density needs precomputed.
class Model {
 public:
  explicit Model(const std::string& hmm_dir) {
    GaussianFile m = ReadGaussians(hmm_dir + "/means");
    GaussianFile v = ReadGaussians(hmm_dir + "/variances");
    if (m.codebooks != v.codebooks || m.densities != v.densities || m.veclen != v.veclen) {
      throw std::runtime_error("speech: the means and variances of " + hmm_dir + " differ");
    }
    phones_ = ReadPhones(hmm_dir + "/mdef");
    if (static_cast<int>(phones_.size()) != m.codebooks) {
      throw std::runtime_error("speech: " + hmm_dir +
                               " is not a phonetically tied model (one codebook per phone)");
    }
    for (int k = 0; k < static_cast<int>(phones_.size()); ++k) index_[phones_[k]] = k;
    densities_ = m.densities;
    veclen_ = m.veclen;
    int off = 0;
    for (const int l : veclen_) {
      stream_offset_.push_back(off);
      off += l;
    }
    dim_ = off;
    mean0_ = std::move(m.values);
    var0_ = std::move(v.values);
    for (float& x : var0_) x = std::max(x, static_cast<float>(kVarianceFloor));
    Apply(Identity());
  }

  [[nodiscard]] Mllr Identity() const {
    Mllr t;
    for (const int l : veclen_) {
      std::vector<double> a(static_cast<std::size_t>(l * l), 0.0);
      for (int i = 0; i < l; ++i) a[At(i, i, l)] = 1.0;
      t.a.push_back(std::move(a));
      t.b.emplace_back(static_cast<std::size_t>(l), 0.0);
      t.h.emplace_back(static_cast<std::size_t>(l), 1.0);
    }
    return t;
  }

  // The means and variances used for scoring become the transformed ones.
  void Apply(const Mllr& t) {
    mean_.resize(mean0_.size());
    inv_var_.resize(var0_.size());
    log_const_.assign(static_cast<std::size_t>(codebooks()) * streams() * densities_, 0.0);
    for (int c = 0; c < codebooks(); ++c) {
      for (int s = 0; s < streams(); ++s) {
        const int l = veclen_[static_cast<std::size_t>(s)];
        for (int g = 0; g < densities_; ++g) {
          const std::size_t base = Offset(c, s, g);
          double lc = 0.0;
          for (int i = 0; i < l; ++i) {
            double mu = t.b[static_cast<std::size_t>(s)][static_cast<std::size_t>(i)];
            for (int j = 0; j < l; ++j) {
              mu += t.a[static_cast<std::size_t>(s)][At(i, j, l)] *
                    mean0_[base + static_cast<std::size_t>(j)];
            }
            const double var = std::max(
                kVarianceFloor, var0_[base + static_cast<std::size_t>(i)] *
                                    t.h[static_cast<std::size_t>(s)][static_cast<std::size_t>(i)]);
            mean_[base + static_cast<std::size_t>(i)] = static_cast<float>(mu);
            inv_var_[base + static_cast<std::size_t>(i)] = static_cast<float>(1.0 / var);
            lc -= 0.5 * std::log(2.0 * std::numbers::pi * var);
          }
          log_const_[Index(c, s, g)] = lc;
        }
      }
    }
  }

  // The means in use become `means` (the variances stay).
  void SetMeans(const std::vector<float>& means) { mean_ = means; }

  // log N(o_s; density g of codebook c, stream s) for each g, into `out` (densities values).
  void LogDensities(int c, int s, const float* o, double* out) const {
    const int l = veclen_[static_cast<std::size_t>(s)];
    for (int g = 0; g < densities_; ++g) {
      const std::size_t base = Offset(c, s, g);
      const float* mu = mean_.data() + base;
      const float* iv = inv_var_.data() + base;
      float d = 0.0F;
      for (int i = 0; i < l; ++i) {
        const float x = o[i] - mu[i];
        d += x * x * iv[i];
      }
      out[g] = log_const_[Index(c, s, g)] - 0.5 * static_cast<double>(d);
    }
  }

  // The frame's log likelihood under codebook c, the densities weighted alike, each stream's
  // mixture approximated by its best density (the alignment needs only the order).
  [[nodiscard]] double Score(int c, const float* frame, std::vector<double>* scratch) const {
    scratch->resize(static_cast<std::size_t>(densities_));
    double total = 0.0;
    for (int s = 0; s < streams(); ++s) {
      LogDensities(c, s, frame + stream_offset_[static_cast<std::size_t>(s)], scratch->data());
      total += *std::max_element(scratch->begin(), scratch->end()) - std::log(densities_);
    }
    return total;
  }

  [[nodiscard]] int Phone(const std::string& name) const {
    const auto it = index_.find(name);
    return it == index_.end() ? -1 : it->second;
  }
  [[nodiscard]] bool IsFiller(int c) const {
    const std::string& n = phones_[static_cast<std::size_t>(c)];
    return n == "SIL" || (!n.empty() && n.front() == '+');
  }
  [[nodiscard]] int codebooks() const { return static_cast<int>(phones_.size()); }
  [[nodiscard]] int streams() const { return static_cast<int>(veclen_.size()); }
  [[nodiscard]] int densities() const { return densities_; }
  [[nodiscard]] int dim() const { return dim_; }
  [[nodiscard]] const std::vector<int>& veclen() const { return veclen_; }
  [[nodiscard]] int stream_offset(int s) const {
    return stream_offset_[static_cast<std::size_t>(s)];
  }
  [[nodiscard]] std::size_t Offset(int c, int s, int g) const {
    return (static_cast<std::size_t>(c) * densities_) * dim_ +
           static_cast<std::size_t>(densities_) * stream_offset_[static_cast<std::size_t>(s)] +
           static_cast<std::size_t>(g) * veclen_[static_cast<std::size_t>(s)];
  }
  [[nodiscard]] std::size_t Index(int c, int s, int g) const {
    return (static_cast<std::size_t>(c) * streams() + s) * densities_ + g;
  }
  [[nodiscard]] const std::vector<float>& means() const { return mean_; }
  // The variances in use (the floor applied).
  [[nodiscard]] std::vector<float> variances() const {
    std::vector<float> v(inv_var_.size());
    for (std::size_t k = 0; k < v.size(); ++k) v[k] = 1.0F / inv_var_[k];
    return v;
  }
  [[nodiscard]] const std::vector<float>& original_means() const { return mean0_; }
  [[nodiscard]] const std::vector<float>& original_variances() const { return var0_; }

 private:
  std::vector<std::string> phones_;
  std::map<std::string, int> index_;
  int densities_ = 0;
  int dim_ = 0;
  std::vector<int> veclen_;
  std::vector<int> stream_offset_;
  std::vector<float> mean0_, var0_;  // as shipped
  std::vector<float> mean_, inv_var_;
  std::vector<double> log_const_;
};

// One recording ready for alignment: its features and its phone sequence, silence optional
// before, between and after the words.
struct Utterance {
  Features features;
  std::vector<int> phones;
  std::vector<bool> optional;
};

constexpr int kStatesPerPhone = 3;  // the en-us model's HMM topology

// The codebook of each frame on the best path through the phones (three states each, every
// state at least one frame); empty when the recording is too short for its phones.
std::vector<int> Align(const Model& model, const Utterance& u) {
  const int frames = u.features.frames;
  const int dim = u.features.dimension();
  const int n_states = static_cast<int>(u.phones.size()) * kStatesPerPhone;
  // Emission per frame and distinct phone.
  std::map<int, int> column;
  for (const int p : u.phones) column.emplace(p, static_cast<int>(column.size()));
  std::vector<double> emit(static_cast<std::size_t>(frames) * column.size());
  std::vector<double> scratch;
  for (int t = 0; t < frames; ++t) {
    const float* o = u.features.values.data() + static_cast<std::size_t>(t) * dim;
    for (const auto& [p, col] : column) {
      emit[static_cast<std::size_t>(t) * column.size() + col] = model.Score(p, o, &scratch);
    }
  }
  constexpr double kNone = -std::numeric_limits<double>::infinity();
  std::vector<double> score(static_cast<std::size_t>(n_states), kNone), next(score.size());
  std::vector<std::int32_t> from(static_cast<std::size_t>(frames) * n_states, -1);
  auto e = [&](int t, int state) {
    return emit[static_cast<std::size_t>(t) * column.size() +
                column.at(u.phones[static_cast<std::size_t>(state / kStatesPerPhone)])];
  };
  const int last = static_cast<int>(u.phones.size()) - 1;
  score[0] = e(0, 0);
  if (u.optional[0] && last >= 1) score[kStatesPerPhone] = e(0, kStatesPerPhone);
  for (int t = 1; t < frames; ++t) {
    std::fill(next.begin(), next.end(), kNone);
    for (int j = 0; j < n_states; ++j) {
      double best = score[static_cast<std::size_t>(j)];
      int arg = j;
      if (j > 0 && score[static_cast<std::size_t>(j - 1)] > best) {
        best = score[static_cast<std::size_t>(j - 1)];
        arg = j - 1;
      }
      // Into a phone's first state past an optional silence before it.
      const int phone = j / kStatesPerPhone;
      if (j % kStatesPerPhone == 0 && phone >= 2 &&
          u.optional[static_cast<std::size_t>(phone - 1)]) {
        const int skip = (phone - 1) * kStatesPerPhone - 1;
        if (score[static_cast<std::size_t>(skip)] > best) {
          best = score[static_cast<std::size_t>(skip)];
          arg = skip;
        }
      }
      if (best == kNone) continue;
      next[static_cast<std::size_t>(j)] = best + e(t, j);
      from[static_cast<std::size_t>(t) * n_states + j] = arg;
    }
    std::swap(score, next);
  }
  int end = n_states - 1;
  if (u.optional[static_cast<std::size_t>(last)] && last >= 1 &&
      score[static_cast<std::size_t>(n_states - 1 - kStatesPerPhone)] >
          score[static_cast<std::size_t>(end)]) {
    end = n_states - 1 - kStatesPerPhone;
  }
  if (score[static_cast<std::size_t>(end)] == kNone) return {};
  std::vector<int> path(static_cast<std::size_t>(frames));
  for (int t = frames - 1, j = end; t >= 0; --t) {
    path[static_cast<std::size_t>(t)] = u.phones[static_cast<std::size_t>(j / kStatesPerPhone)];
    if (t > 0) j = from[static_cast<std::size_t>(t) * n_states + j];
  }
  return path;
}

// Per codebook, stream and density: the posterior-weighted count, sum and sum of squares.
struct Statistics {
  std::vector<double> occupancy;    // Model::Index order
  std::vector<double> sum, sum_sq;  // Model::Offset order
  long frames = 0;
  double log_likelihood = 0.0;  // of the aligned speech frames, summed
};

void Accumulate(const Model& model, const Utterance& u, const std::vector<int>& path,
                Statistics* st) {
  const int dim = u.features.dimension();
  std::vector<double> ll(static_cast<std::size_t>(model.densities()));
  for (int t = 0; t < u.features.frames; ++t) {
    const int c = path[static_cast<std::size_t>(t)];
    if (model.IsFiller(c)) continue;
    ++st->frames;
    const float* o = u.features.values.data() + static_cast<std::size_t>(t) * dim;
    for (int s = 0; s < model.streams(); ++s) {
      const float* os = o + model.stream_offset(s);
      model.LogDensities(c, s, os, ll.data());
      const double top = *std::max_element(ll.begin(), ll.end());
      double z = 0.0;
      for (double& x : ll) z += (x = std::exp(x - top));
      st->log_likelihood += top + std::log(z / model.densities());
      const int l = model.veclen()[static_cast<std::size_t>(s)];
      for (int g = 0; g < model.densities(); ++g) {
        const double gamma = ll[static_cast<std::size_t>(g)] / z;
        if (gamma < 1e-6) continue;
        st->occupancy[model.Index(c, s, g)] += gamma;
        const std::size_t base = model.Offset(c, s, g);
        for (int i = 0; i < l; ++i) {
          st->sum[base + static_cast<std::size_t>(i)] += gamma * os[i];
          st->sum_sq[base + static_cast<std::size_t>(i)] += gamma * os[i] * os[i];
        }
      }
    }
  }
}

// The transform that best explains the statistics, row by row: W_i = G_i^-1 k_i with
// G_i = sum occupancy / var_i xi xi^T and k_i = sum (posterior-weighted sum_i) / var_i xi, xi
// the original mean extended by 1, and `prior_frames` frames' worth of evidence for the identity.
Mllr Solve(const Model& model, const Statistics& st, const AdaptationOptions& o) {
  Mllr t = model.Identity();
  const std::vector<float>& mu = model.original_means();
  const std::vector<float>& var = model.original_variances();
  for (int s = 0; s < model.streams(); ++s) {
    const int l = model.veclen()[static_cast<std::size_t>(s)];
    for (int i = 0; i < l; ++i) {
      Eigen::MatrixXd g = Eigen::MatrixXd::Zero(l + 1, l + 1);
      Eigen::VectorXd k = Eigen::VectorXd::Zero(l + 1);
      double occ_total = 0.0;
      for (int c = 0; c < model.codebooks(); ++c) {
        for (int d = 0; d < model.densities(); ++d) {
          const double occ = st.occupancy[model.Index(c, s, d)];
          if (occ <= 0.0) continue;
          const std::size_t base = model.Offset(c, s, d);
          Eigen::VectorXd xi(l + 1);
          for (int j = 0; j < l; ++j) xi[j] = mu[base + static_cast<std::size_t>(j)];
          xi[l] = 1.0;
          const double w = 1.0 / var[base + static_cast<std::size_t>(i)];
          g.noalias() += (occ * w) * xi * xi.transpose();
          k.noalias() += (st.sum[base + static_cast<std::size_t>(i)] * w) * xi;
          occ_total += occ;
        }
      }
      if (occ_total <= 0.0) continue;
      Eigen::VectorXd identity = Eigen::VectorXd::Zero(l + 1);
      identity[i] = 1.0;
      // Fake frames whose observations are the means themselves: they pull toward the identity.
      const double lambda = o.prior_frames / occ_total;
      const Eigen::MatrixXd g_reg = g * (1.0 + lambda);
      const Eigen::VectorXd k_reg = k + lambda * g * identity;
      const Eigen::LDLT<Eigen::MatrixXd> ldlt(g_reg);
      if (ldlt.info() != Eigen::Success) continue;
      const Eigen::VectorXd w = ldlt.solve(k_reg);
      if (!w.allFinite()) continue;
      for (int j = 0; j < l; ++j) {
        t.a[static_cast<std::size_t>(s)][At(i, j, l)] = w[j];
      }
      t.b[static_cast<std::size_t>(s)][static_cast<std::size_t>(i)] = w[l];
    }
    if (!o.adapt_variances) continue;
    // A scale per dimension of every variance: the squared distance to the adapted means,
    // relative to the variances, per frame (prior: 1).
    for (int i = 0; i < l; ++i) {
      double num = 0.0;
      double den = 0.0;
      for (int c = 0; c < model.codebooks(); ++c) {
        for (int d = 0; d < model.densities(); ++d) {
          const double occ = st.occupancy[model.Index(c, s, d)];
          if (occ <= 0.0) continue;
          const std::size_t base = model.Offset(c, s, d);
          double m = t.b[static_cast<std::size_t>(s)][static_cast<std::size_t>(i)];
          for (int j = 0; j < l; ++j) {
            m += t.a[static_cast<std::size_t>(s)][At(i, j, l)] *
                 mu[base + static_cast<std::size_t>(j)];
          }
          const double sum = st.sum[base + static_cast<std::size_t>(i)];
          const double sq = st.sum_sq[base + static_cast<std::size_t>(i)];
          num += (sq - 2.0 * m * sum + occ * m * m) / var[base + static_cast<std::size_t>(i)];
          den += occ;
        }
      }
      const double h = (num + o.prior_frames) / (den + o.prior_frames);
      t.h[static_cast<std::size_t>(s)][static_cast<std::size_t>(i)] = std::clamp(h, 0.25, 4.0);
    }
  }
  return t;
}

}  // namespace

std::string Mllr::Text() const {
  std::ostringstream out;
  out.precision(9);
  out << "1\n" << a.size() << "\n";
  for (std::size_t s = 0; s < a.size(); ++s) {
    const std::size_t l = b[s].size();
    out << l << "\n";
    for (std::size_t i = 0; i < l; ++i) {
      for (std::size_t j = 0; j < l; ++j) out << a[s][i * l + j] << (j + 1 < l ? " " : "\n");
    }
    for (std::size_t i = 0; i < l; ++i) out << b[s][i] << (i + 1 < l ? " " : "\n");
    for (std::size_t i = 0; i < l; ++i) out << h[s][i] << (i + 1 < l ? " " : "\n");
  }
  return out.str();
}

void Mllr::Write(const std::string& path) const {
  std::ofstream f(path);
  f << Text();
  if (!f) throw std::runtime_error("speech: cannot write " + path);
}

void Adaptation::Write(const std::string& dir) const {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("speech: cannot make " + dir + ": " + ec.message());
  WriteGaussians(dir + "/means", codebooks, densities, veclen, means);
  WriteGaussians(dir + "/variances", codebooks, densities, veclen, variances);
  mllr.Write(dir + "/mllr");
}

Adaptation Adapt(const std::vector<Prompted>& recordings, const RecognizerOptions& options,
                 const AdaptationOptions& adaptation, AdaptationReport* report) {
  if (!options.speaker.empty()) {
    throw std::invalid_argument("speech: adaptation starts from the model as shipped");
  }
  AdaptationReport r;
  Model model(options.model_dir + "/en-us");
  const auto dictionary = internal::ReadDictionary(options.model_dir + "/cmudict-en-us.dict");
  const int silence = model.Phone("SIL");
  Recognizer front_end(dialogue::NluData{}, options);
  std::vector<Utterance> utterances;
  for (const Prompted& p : recordings) {
    Utterance u;
    std::string missing;
    for (const std::string& w : internal::Words(internal::SpokenWords(p.text))) {
      const auto it = dictionary.find(w);
      if (it == dictionary.end()) {
        missing = w;
        break;
      }
      u.phones.push_back(silence);
      u.optional.push_back(true);
      for (const std::string& ph : it->second) {
        const int c = model.Phone(ph);
        if (c < 0) {
          missing = w;
          break;
        }
        u.phones.push_back(c);
        u.optional.push_back(false);
      }
    }
    if (!missing.empty()) {
      r.skipped.push_back(p.name + ": the dictionary cannot say \"" + missing + "\"");
      continue;
    }
    if (u.phones.empty()) {
      r.skipped.push_back(p.name + ": no words in its prompt");
      continue;
    }
    u.phones.push_back(silence);
    u.optional.push_back(true);
    u.features = front_end.FeaturesOf(p.audio);
    if (u.features.frames < static_cast<int>(u.phones.size()) * kStatesPerPhone) {
      r.skipped.push_back(p.name + ": too short for its prompt");
      continue;
    }
    utterances.push_back(std::move(u));
  }
  Mllr t = model.Identity();
  Statistics last;
  auto pass = [&](bool estimate) {
    Statistics st;
    const std::size_t n_gauss =
        static_cast<std::size_t>(model.codebooks()) * model.streams() * model.densities();
    st.occupancy.assign(n_gauss, 0.0);
    st.sum.assign(model.original_means().size(), 0.0);
    st.sum_sq.assign(model.original_means().size(), 0.0);
    int used = 0;
    for (const Utterance& u : utterances) {
      const std::vector<int> path = Align(model, u);
      if (path.empty()) continue;
      ++used;
      Accumulate(model, u, path, &st);
    }
    r.used = used;
    r.frames = st.frames;
    const double per_frame = st.frames > 0 ? st.log_likelihood / st.frames : 0.0;
    if (estimate && st.frames >= adaptation.min_frames) t = Solve(model, st, adaptation);
    last = std::move(st);
    return per_frame;
  };
  for (int k = 0; k < adaptation.iterations; ++k) {
    const double ll = pass(true);
    if (k == 0) r.log_likelihood_before = ll;
    if (r.frames < adaptation.min_frames) break;
    model.Apply(t);
  }
  r.log_likelihood_after = pass(false);
  Adaptation out;
  out.mllr = t;
  out.codebooks = model.codebooks();
  out.densities = model.densities();
  out.veclen = model.veclen();
  out.means = model.means();
  out.variances = model.variances();
  if (adaptation.map_tau > 0.0 && r.frames >= adaptation.min_frames) {
    // MAP: each mean toward its frames' mean, the MLLR-adapted mean the prior, weighted by tau.
    for (int c = 0; c < model.codebooks(); ++c) {
      for (int st = 0; st < model.streams(); ++st) {
        for (int g = 0; g < model.densities(); ++g) {
          const double occ = last.occupancy[model.Index(c, st, g)];
          if (occ <= 0.0) continue;
          const std::size_t base = model.Offset(c, st, g);
          for (int i = 0; i < model.veclen()[static_cast<std::size_t>(st)]; ++i) {
            float& mu = out.means[base + static_cast<std::size_t>(i)];
            mu = static_cast<float>(
                (adaptation.map_tau * mu + last.sum[base + static_cast<std::size_t>(i)]) /
                (adaptation.map_tau + occ));
          }
        }
      }
    }
    model.SetMeans(out.means);
    r.log_likelihood_after = pass(false);
  }
  if (r.frames < adaptation.min_frames) {
    r.skipped.push_back("all: " + std::to_string(r.frames) + " frames of speech, " +
                        std::to_string(adaptation.min_frames) +
                        " needed: the model is left as shipped");
  }
  if (report != nullptr) *report = r;
  return out;
}

std::vector<std::string> CalibrateKeywords(const std::vector<Prompted>& recordings,
                                           RecognizerOptions options, double max_false_alarm_rate,
                                           std::map<std::string, int>* false_alarms,
                                           int* without_cue) {
  const std::vector<std::string> candidates = SpokenCues();
  options.keywords = candidates;
  Recognizer spotter(dialogue::NluData{}, options);
  std::map<std::string, int> count;
  int n = 0;
  for (const Prompted& p : recordings) {
    if (dialogue::FindCues(dialogue::Normalise(p.text)).any()) continue;
    ++n;
    for (const std::string& w : spotter.Spot(p.audio)) ++count[w];
  }
  if (false_alarms != nullptr) *false_alarms = count;
  if (without_cue != nullptr) *without_cue = n;
  std::vector<std::string> out;
  if (n == 0) return out;
  for (const std::string& c : candidates) {
    if (count[c] < max_false_alarm_rate * n) out.push_back(c);
  }
  return out;
}

}  // namespace rad::speech
