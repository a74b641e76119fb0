#include "dictionary.h"

#include <cctype>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rad::speech::internal {

std::vector<std::string> Words(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::string SpokenWords(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const char l = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    out.push_back((l >= 'a' && l <= 'z') || l == '\'' ? l : ' ');
  }
  return out;
}

std::map<std::string, std::vector<std::string>> ReadDictionary(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("speech: no pronouncing dictionary at " + path);
  std::map<std::string, std::vector<std::string>> out;
  for (std::string line; std::getline(in, line);) {
    const std::size_t space = line.find(' ');
    if (space == std::string::npos) continue;
    std::string w = line.substr(0, space);
    if (const std::size_t alt = w.find('('); alt != std::string::npos) w.resize(alt);  // "read(2)"
    out.emplace(w, Words(line.substr(space)));  // the first pronunciation stays
  }
  return out;
}

}  // namespace rad::speech::internal
