#include "rad/dialogue/entity_extractor.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "rad/dialogue/text.h"

namespace rad::dialogue {
namespace {

std::uint64_t Hash(std::string_view kind, std::string_view value) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a, 64 bit
  for (const char c : kind) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  h = (h ^ 0xFFU) * 1099511628211ULL;
  for (const char c : value) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  return h;
}

bool IsWordByte(unsigned char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c >= 0x80;
}

// A tag sequence must open an entity before continuing it: I-e only after B-e or I-e.
bool Allowed(const std::vector<std::string>& tags, std::size_t prev, std::size_t tag) {
  if (tags[tag][0] != 'I') return true;
  return prev != 0 && tags[prev].substr(2) == tags[tag].substr(2);
}

}  // namespace

std::vector<WordToken> WordTokens(std::string_view text) {
  std::vector<WordToken> out;
  std::size_t i = 0;
  while (i < text.size()) {
    if (!IsWordByte(static_cast<unsigned char>(text[i]))) {
      ++i;
      continue;
    }
    WordToken t;
    t.start = i;
    // A word runs over letters, digits and non-ASCII bytes; an apostrophe inside it is dropped.
    while (i < text.size()) {
      const auto c = static_cast<unsigned char>(text[i]);
      if (IsWordByte(c)) {
        t.lower.push_back((c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a')
                                                 : static_cast<char>(c));
        ++i;
      } else if (c == '\'' && i + 1 < text.size() &&
                 IsWordByte(static_cast<unsigned char>(text[i + 1]))) {
        ++i;
      } else {
        break;
      }
    }
    t.end = i;
    out.push_back(std::move(t));
  }
  return out;
}

std::size_t CharOffset(std::string_view text, std::size_t byte_offset) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < byte_offset && i < text.size(); ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++n;
  }
  return n;
}

std::vector<std::uint8_t> EntityExtractor::LookupMarks(const std::vector<WordToken>& tokens) const {
  std::vector<std::uint8_t> marks(tokens.size(), 0);
  for (std::size_t l = 0; l < lookups_.size() && l < 254; ++l) {
    for (const auto& phrase : lookups_[l].phrases) {
      for (std::size_t i = 0; i + phrase.size() <= tokens.size(); ++i) {
        std::size_t k = 0;
        while (k < phrase.size() && tokens[i + k].lower == phrase[k]) ++k;
        if (k != phrase.size()) continue;
        for (k = 0; k < phrase.size(); ++k) {
          if (marks[i + k] == 0) marks[i + k] = static_cast<std::uint8_t>(l + 1);
        }
      }
    }
  }
  return marks;
}

std::vector<std::uint64_t> EntityExtractor::StaticFeatures(
    const std::vector<WordToken>& tokens) const {
  const std::vector<std::uint8_t> in_lookup = LookupMarks(tokens);
  std::vector<std::uint64_t> out(tokens.size() * kStatic, 0);
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::string& w = tokens[i].lower;
    const bool digits =
        std::all_of(w.begin(), w.end(), [](char c) { return c >= '0' && c <= '9'; });
    std::uint64_t* f = out.data() + i * kStatic;
    f[0] = Hash("b", "");
    f[1] = Hash("w", w);
    f[2] = Hash("p3", w.substr(0, 3));
    f[3] = Hash("shape", digits ? "d" : "x");
    f[4] = Hash("w-1", i > 0 ? std::string_view(tokens[i - 1].lower) : "<s>");
    f[5] = Hash("w+1", i + 1 < tokens.size() ? std::string_view(tokens[i + 1].lower) : "</s>");
    if (in_lookup[i] != 0) f[6] = Hash("lookup", lookups_[in_lookup[i] - 1].name);
  }
  return out;
}

void EntityExtractor::Features(const std::vector<std::uint64_t>& fixed, std::size_t i,
                               std::size_t prev_tag, std::vector<std::uint64_t>* out) {
  out->clear();
  for (std::size_t k = 0; k < kStatic; ++k) {
    if (fixed[i * kStatic + k] != 0) out->push_back(fixed[i * kStatic + k]);
  }
  // The previous tag, alone and with the word: mixed into fixed hashes, no strings built.
  const std::uint64_t tag = (prev_tag + 1) * 0x9E3779B97F4A7C15ULL;
  out->push_back((Hash("t-1", "") ^ tag) * 1099511628211ULL);
  out->push_back((fixed[i * kStatic + 1] ^ tag) * 1099511628211ULL);
}

void EntityExtractor::Scores(const std::vector<std::uint64_t>& features,
                             std::vector<float>* scores) const {
  scores->assign(tags_.size(), 0.0F);
  for (const std::uint64_t f : features) {
    const auto it = rows_.find(f);
    if (it == rows_.end()) continue;
    const float* w = weights_.data() + static_cast<std::size_t>(it->second) * tags_.size();
    for (std::size_t t = 0; t < tags_.size(); ++t) (*scores)[t] += w[t];
  }
}

EntityExtractor EntityExtractor::Train(const NluData& data, const NluConfig& config) {
  EntityExtractor m;
  std::set<std::string> annotated;
  for (const NluIntent& intent : data.intents) {
    for (const NluExample& ex : intent.examples) {
      for (const NluEntity& e : ex.entities) {
        if (!annotated.insert(e.entity).second) continue;
        if (config.entity_extractor) {
          m.tags_.push_back("B-" + e.entity);
          m.tags_.push_back("I-" + e.entity);
        }
      }
    }
  }
  for (const NluPatternSet& set : data.lookups) {
    Lookup l{set.name, {}, config.regex_entities && annotated.count(set.name) != 0};
    for (const std::string& item : set.items) {
      std::vector<std::string> words;
      for (const WordToken& t : WordTokens(item)) words.push_back(t.lower);
      if (!words.empty()) l.phrases.push_back(std::move(words));
    }
    m.lookups_.push_back(std::move(l));
  }
  if (config.regex_entities) {
    for (const NluPatternSet& set : data.regexes) {
      if (annotated.count(set.name) == 0) continue;  // a regex only for features, as in Rasa
      for (const std::string& p : set.items) {
        m.regexes_.push_back({set.name, std::regex(p, std::regex::ECMAScript | std::regex::icase)});
      }
    }
  }
  if (config.synonyms) {
    for (const auto& [text, value] : data.synonyms) m.synonyms_[AsciiLower(text)] = value;
  }
  if (m.tags_.size() <= 1) return m;

  // Averaged perceptron, greedy left to right on the tagger's own previous tag.
  const std::size_t num_tags = m.tags_.size();
  std::vector<float> totals;  // sum of step * update, beside weights_
  float step = 1.0F;
  std::vector<std::uint64_t> features;
  std::vector<float> scores;
  struct Prepared {
    std::vector<std::uint64_t> fixed;
    std::vector<std::size_t> gold;
  };
  std::vector<Prepared> prepared;
  for (const NluIntent& intent : data.intents) {
    for (const NluExample& ex : intent.examples) {
      const std::vector<WordToken> tokens = WordTokens(ex.text);
      std::vector<std::size_t> gold(tokens.size(), 0);
      for (const NluEntity& e : ex.entities) {
        const auto b = static_cast<std::size_t>(
            std::find(m.tags_.begin(), m.tags_.end(), "B-" + e.entity) - m.tags_.begin());
        bool first = true;
        for (std::size_t i = 0; i < tokens.size(); ++i) {
          if (tokens[i].start < e.end && tokens[i].end > e.start) {
            gold[i] = first ? b : b + 1;
            first = false;
          }
        }
      }
      prepared.push_back({m.StaticFeatures(tokens), std::move(gold)});
    }
  }
  for (int epoch = 0; epoch < config.entity_epochs; ++epoch) {
    for (const Prepared& ex : prepared) {
      std::size_t prev = 0;
      for (std::size_t i = 0; i < ex.gold.size(); ++i, step += 1.0F) {
        Features(ex.fixed, i, prev, &features);
        m.Scores(features, &scores);
        std::size_t guess = 0;
        for (std::size_t t = 1; t < num_tags; ++t) {
          if (Allowed(m.tags_, prev, t) && scores[t] > scores[guess]) guess = t;
        }
        if (guess != ex.gold[i]) {
          for (const std::uint64_t f : features) {
            const auto [it, fresh] = m.rows_.emplace(f, static_cast<std::uint32_t>(m.rows_.size()));
            if (fresh) {
              m.weights_.resize(m.rows_.size() * num_tags, 0.0F);
              totals.resize(m.rows_.size() * num_tags, 0.0F);
            }
            const std::size_t row = static_cast<std::size_t>(it->second) * num_tags;
            m.weights_[row + ex.gold[i]] += 1.0F;
            m.weights_[row + guess] -= 1.0F;
            totals[row + ex.gold[i]] += step;
            totals[row + guess] -= step;
          }
        }
        prev = guess;
      }
    }
  }
  for (std::size_t k = 0; k < m.weights_.size(); ++k) m.weights_[k] -= totals[k] / step;
  m.learnt_ = true;
  return m;
}

std::vector<ExtractedEntity> EntityExtractor::Extract(std::string_view text) const {
  struct Span {
    std::size_t start, end;  // bytes
    std::string entity;
    double confidence;
    const char* extractor;
  };
  std::vector<Span> spans;
  const std::vector<WordToken> tokens = WordTokens(text);
  if (learnt_) {
    const std::vector<std::uint64_t> fixed = StaticFeatures(tokens);
    std::vector<std::uint64_t> features;
    std::vector<float> scores;
    std::size_t prev = 0;
    for (std::size_t i = 0; i < tokens.size(); ++i) {
      Features(fixed, i, prev, &features);
      Scores(features, &scores);
      std::size_t tag = 0;
      for (std::size_t t = 1; t < tags_.size(); ++t) {
        if (Allowed(tags_, prev, t) && scores[t] > scores[tag]) tag = t;
      }
      // Confidence: the softmax of the allowed tags' scores at the chosen one.
      double sum = 0.0;
      for (std::size_t t = 0; t < tags_.size(); ++t) {
        if (Allowed(tags_, prev, t)) sum += std::exp(static_cast<double>(scores[t] - scores[tag]));
      }
      const double p = 1.0 / sum;
      if (tags_[tag][0] == 'B') {
        spans.push_back(
            {tokens[i].start, tokens[i].end, tags_[tag].substr(2), p, "LinearEntityExtractor"});
      } else if (tags_[tag][0] == 'I' && !spans.empty()) {
        spans.back().end = tokens[i].end;
        spans.back().confidence = std::min(spans.back().confidence, p);
      }
      prev = tag;
    }
  }
  for (const Pattern& p : regexes_) {
    const std::string s(text);
    for (auto it = std::sregex_iterator(s.begin(), s.end(), p.regex); it != std::sregex_iterator();
         ++it) {
      if (it->length() == 0) continue;
      const auto b = static_cast<std::size_t>(it->position());
      spans.push_back(
          {b, b + static_cast<std::size_t>(it->length()), p.entity, 1.0, "RegexEntityExtractor"});
    }
  }
  for (const Lookup& l : lookups_) {
    if (!l.extract) continue;
    for (const auto& phrase : l.phrases) {
      for (std::size_t i = 0; i + phrase.size() <= tokens.size(); ++i) {
        std::size_t k = 0;
        while (k < phrase.size() && tokens[i + k].lower == phrase[k]) ++k;
        if (k == phrase.size()) {
          spans.push_back(
              {tokens[i].start, tokens[i + k - 1].end, l.name, 1.0, "RegexEntityExtractor"});
        }
      }
    }
  }
  // By position; an entity found by the matchers and the tagger alike is reported once, exact.
  std::stable_sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) {
    if (a.start != b.start) return a.start < b.start;
    if (a.end != b.end) return a.end < b.end;
    return a.entity < b.entity;
  });
  std::vector<ExtractedEntity> out;
  for (std::size_t i = 0; i < spans.size(); ++i) {
    const Span& s = spans[i];
    bool duplicate = false;
    for (std::size_t j = 0; j < spans.size(); ++j) {
      const Span& o = spans[j];
      if (j == i || o.start != s.start || o.end != s.end || o.entity != s.entity) continue;
      // Keep the matcher's (exact) reading; between equals, the first.
      const bool o_exact = std::string_view(o.extractor) == "RegexEntityExtractor";
      const bool s_exact = std::string_view(s.extractor) == "RegexEntityExtractor";
      if ((o_exact && !s_exact) || (o_exact == s_exact && j < i)) duplicate = true;
    }
    if (duplicate) continue;
    ExtractedEntity e;
    e.entity = s.entity;
    e.value = std::string(text.substr(s.start, s.end - s.start));
    e.start = CharOffset(text, s.start);
    e.end = CharOffset(text, s.end);
    e.confidence = s.confidence;
    e.extractor = s.extractor;
    if (const auto it = synonyms_.find(AsciiLower(e.value)); it != synonyms_.end()) {
      e.value = it->second;
      e.synonym_mapped = true;
    }
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace rad::dialogue
