// The pronouncing dictionary and the words of a message as it spells them (internal to
// rad::speech).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace rad::speech::internal {

// The words of `s`, split at white space.
std::vector<std::string> Words(const std::string& s);

// Lower case, apostrophes kept (the dictionary spells "it's", "i'll"), anything else a space.
std::string SpokenWords(const std::string& text);

// Each word of a CMU-format dictionary and the phones of its first pronunciation.
// @throws std::runtime_error naming `path` when it cannot be read.
std::map<std::string, std::vector<std::string>> ReadDictionary(const std::string& path);

}  // namespace rad::speech::internal
