#include "model_files.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rad::speech::internal {

namespace {

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("speech: cannot read the acoustic model's " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::int32_t Int32At(const std::string& bytes, std::size_t at, bool swap, const std::string& path) {
  if (at + 4 > bytes.size()) throw std::runtime_error("speech: " + path + " ends early");
  std::uint32_t v = 0;
  std::memcpy(&v, bytes.data() + at, 4);
  if (swap) v = __builtin_bswap32(v);
  std::int32_t out = 0;
  std::memcpy(&out, &v, 4);
  return out;
}

}  // namespace

GaussianFile ReadGaussians(const std::string& path) {
  const std::string bytes = ReadAll(path);
  const std::size_t end = bytes.find("endhdr\n");
  if (end == std::string::npos) throw std::runtime_error("speech: " + path + " has no header");
  std::size_t at = end + 7;
  const std::int32_t magic = Int32At(bytes, at, false, path);
  const bool swap = magic != 0x11223344;
  if (swap && Int32At(bytes, at, true, path) != 0x11223344) {
    throw std::runtime_error("speech: " + path + " has no byte-order mark");
  }
  at += 4;
  GaussianFile g;
  g.codebooks = Int32At(bytes, at, swap, path);
  const int streams = Int32At(bytes, at + 4, swap, path);
  g.densities = Int32At(bytes, at + 8, swap, path);
  at += 12;
  if (g.codebooks <= 0 || streams <= 0 || streams > 8 || g.densities <= 0) {
    throw std::runtime_error("speech: " + path + " has impossible counts");
  }
  long total = 0;
  for (int s = 0; s < streams; ++s, at += 4) {
    g.veclen.push_back(Int32At(bytes, at, swap, path));
    if (g.veclen.back() <= 0 || g.veclen.back() > 128) {
      throw std::runtime_error("speech: " + path + " has an impossible stream length");
    }
    total += static_cast<long>(g.codebooks) * g.densities * g.veclen.back();
  }
  if (Int32At(bytes, at, swap, path) != total) {
    throw std::runtime_error("speech: " + path + " holds another number of values");
  }
  at += 4;
  if (at + static_cast<std::size_t>(total) * 4 > bytes.size()) {
    throw std::runtime_error("speech: " + path + " ends early");
  }
  g.values.resize(static_cast<std::size_t>(total));
  for (long k = 0; k < total; ++k) {
    const std::int32_t bits = Int32At(bytes, at + static_cast<std::size_t>(k) * 4, swap, path);
    std::memcpy(&g.values[static_cast<std::size_t>(k)], &bits, 4);
  }
  return g;
}

void WriteGaussians(const std::string& path, int codebooks, int densities,
                    const std::vector<int>& veclen, const std::vector<float>& values) {
  std::ofstream f(path, std::ios::binary);
  // No "chksum0" line: the reader then checks no checksum.
  f << "s3\nversion 1.0\nendhdr\n";
  auto put = [&f](std::int32_t v) { f.write(reinterpret_cast<const char*>(&v), 4); };
  put(0x11223344);
  put(codebooks);
  put(static_cast<std::int32_t>(veclen.size()));
  put(densities);
  for (const int l : veclen) put(l);
  put(static_cast<std::int32_t>(values.size()));
  f.write(reinterpret_cast<const char*>(values.data()),
          static_cast<std::streamsize>(values.size() * sizeof(float)));
  if (!f) throw std::runtime_error("speech: cannot write " + path);
}

std::vector<std::string> ReadPhones(const std::string& path) {
  const std::string bytes = ReadAll(path);
  const std::int32_t mark = Int32At(bytes, 0, false, path);
  const bool swap = mark != 0x46444d42;  // "BMDF"
  if (swap && Int32At(bytes, 0, true, path) != 0x46444d42) {
    throw std::runtime_error("speech: " + path + " is not a binary model definition");
  }
  const std::int32_t header = Int32At(bytes, 8, swap, path);
  if (header < 0 || static_cast<std::size_t>(header) > bytes.size()) {
    throw std::runtime_error("speech: " + path + " has an impossible header");
  }
  std::size_t at = 12 + static_cast<std::size_t>(header);
  const std::int32_t n = Int32At(bytes, at, swap, path);
  if (n <= 0 || n > 1000) throw std::runtime_error("speech: " + path + " has no phones");
  at += 40;  // ten counts
  std::vector<std::string> names;
  for (int k = 0; k < n; ++k) {
    const std::size_t z = bytes.find('\0', at);
    if (z == std::string::npos) throw std::runtime_error("speech: " + path + " ends early");
    names.push_back(bytes.substr(at, z - at));
    at = z + 1;
  }
  return names;
}

}  // namespace rad::speech::internal
