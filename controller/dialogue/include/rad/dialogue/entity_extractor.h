// Entities, in the manner of Rasa's CRFEntityExtractor, RegexEntityExtractor and
// EntitySynonymMapper: a greedy averaged-perceptron tagger learnt from the annotated examples
// (BIO tags over word tokens; features: the word, its first three letters, its shape, its
// neighbours, the previous tag, and lookup-table membership), plus matchers of the `regex:` and
// `lookup:` entries whose names are annotated entities, then synonyms mapping values.
//
// Training is deterministic: examples in file order, a fixed number of epochs, no randomness.
#pragma once

#include <cstdint>
#include <regex>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "rad/dialogue/training_data.h"

namespace rad::dialogue {

// One entity found in a message, with Rasa's fields. Offsets count characters (code points) of
// the message as given, [start, end), as Rasa's do.
struct ExtractedEntity {
  std::string entity;
  std::string value;  // the text found, or its synonym's value
  std::size_t start = 0;
  std::size_t end = 0;
  double confidence = 1.0;      // Rasa's confidence_entity
  std::string extractor;        // LinearEntityExtractor or RegexEntityExtractor
  bool synonym_mapped = false;  // EntitySynonymMapper changed the value
};

// A word of a message: byte offsets into the text as given, and its lower-cased form (letters,
// digits and non-ASCII bytes; apostrophes dropped, as Normalise() does).
struct WordToken {
  std::size_t start = 0;
  std::size_t end = 0;
  std::string lower;
};
std::vector<WordToken> WordTokens(std::string_view text);

// Code points in text[0, byte_offset).
std::size_t CharOffset(std::string_view text, std::size_t byte_offset);

class EntityExtractor {
 public:
  // Learns from `data`'s annotated examples as `config` asks (LinearEntityExtractor,
  // RegexEntityExtractor, EntitySynonymMapper). With none of them, or no annotations, finds none.
  static EntityExtractor Train(const NluData& data, const NluConfig& config);

  // Entities of `text`, by start offset. Never throws.
  [[nodiscard]] std::vector<ExtractedEntity> Extract(std::string_view text) const;

  [[nodiscard]] const std::vector<std::string>& tags() const { return tags_; }

 private:
  struct Pattern {
    std::string entity;
    std::regex regex;
  };
  struct Lookup {
    std::string name;
    std::vector<std::vector<std::string>> phrases;  // each a sequence of lower-cased words
    bool extract = false;  // its name is an annotated entity: matches are entities
  };
  // The hashed features of every token that do not depend on the tags (kStatic per token, 0 for
  // none), and those of token `i` after `prev_tag` appended to them.
  static constexpr std::size_t kStatic = 7;
  std::vector<std::uint64_t> StaticFeatures(const std::vector<WordToken>& tokens) const;
  static void Features(const std::vector<std::uint64_t>& fixed, std::size_t i, std::size_t prev_tag,
                       std::vector<std::uint64_t>* out);
  // Per token, 1 + the index of a lookup table one of whose phrases covers it (0: none).
  std::vector<std::uint8_t> LookupMarks(const std::vector<WordToken>& tokens) const;
  void Scores(const std::vector<std::uint64_t>& features, std::vector<float>* scores) const;

  std::vector<std::string> tags_{"O"};  // "O", then B-<entity> and I-<entity> per entity
  std::unordered_map<std::uint64_t, std::uint32_t> rows_;  // feature hash -> row of weights_
  std::vector<float> weights_;                             // [row][tag]
  std::vector<Pattern> regexes_;
  std::vector<Lookup> lookups_;  // every lookup table is also a tagger feature
  std::unordered_map<std::string, std::string> synonyms_;  // lower-cased text -> value
  bool learnt_ = false;
};

}  // namespace rad::dialogue
