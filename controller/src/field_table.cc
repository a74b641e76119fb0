#include "rad/common/field_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace rad {

std::string ShortestNumber(double v) {
  char buffer[32];
  int digits = 1;
  for (; digits < 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
    if (std::strtod(buffer, nullptr) == v) break;
  }
  // Whole numbers up to 1e15 keep their digits ("300", not "3e+02").
  const double a = std::fabs(v);
  if (a >= 1.0 && a < 1e15) digits = std::max(digits, static_cast<int>(std::log10(a)) + 1);
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  return buffer;
}

std::string RangeText(double lo, double hi) {
  const double big = std::numeric_limits<double>::max();
  return "[" + (lo <= -big ? std::string("any") : ShortestNumber(lo)) + ", " +
         (hi >= big ? std::string("any") : ShortestNumber(hi)) + "]";
}

std::string FieldsMarkdown(const std::vector<FieldDoc>& rows) {
  std::string out = "| key | unit | range | default | meaning |\n|---|---|---|---|---|\n";
  for (const FieldDoc& r : rows) {
    out += "| `" + r.key + "` | " + r.unit + " | " + r.range + " | " + r.default_value + " | " +
           r.doc + " |\n";
  }
  return out;
}

std::string ReplaceFieldBlocks(const std::string& text,
                               const std::map<std::string, std::string>& blocks,
                               std::vector<std::string>* unknown) {
  static const std::string kOpen = "<!-- fields: ";
  static const std::string kClose = "<!-- /fields -->";
  std::string out;
  std::size_t at = 0;
  while (true) {
    const std::size_t open = text.find(kOpen, at);
    if (open == std::string::npos) break;
    const std::size_t name_end = text.find(" -->", open);
    const std::size_t close = text.find(kClose, open);
    if (name_end == std::string::npos || close == std::string::npos) break;
    const std::string name = text.substr(open + kOpen.size(), name_end - open - kOpen.size());
    const std::size_t body = name_end + 4;
    out += text.substr(at, body - at);
    auto it = blocks.find(name);
    if (it != blocks.end()) {
      out += "\n" + it->second;
    } else {
      if (unknown != nullptr) unknown->push_back(name);
      out += text.substr(body, close - body);
    }
    at = close;
  }
  return out + text.substr(at);
}

}  // namespace rad
