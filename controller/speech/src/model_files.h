// The acoustic model's files (internal to rad::speech): Sphinx's binary Gaussian parameter files
// and the phone names of a binary model definition.
#pragma once

#include <string>
#include <vector>

namespace rad::speech::internal {

// Sphinx's binary Gaussian parameter file (means or variances): a text header up to "endhdr",
// a byte-order mark, the codebook, stream and density counts, each stream's length, the value
// count, then the values (codebook, stream, density, dimension).
struct GaussianFile {
  int codebooks = 0;
  int densities = 0;
  std::vector<int> veclen;
  std::vector<float> values;
};

// @throws std::runtime_error naming `path`: unreadable, no header or byte-order mark, impossible
// counts, or fewer values than it declares.
GaussianFile ReadGaussians(const std::string& path);
// @throws std::runtime_error naming `path` when it cannot be written.
void WriteGaussians(const std::string& path, int codebooks, int densities,
                    const std::vector<int>& veclen, const std::vector<float>& values);
// The context-independent phone names of a binary model definition, in codebook order (a
// phonetically tied model has one codebook per such phone). @throws std::runtime_error naming it.
std::vector<std::string> ReadPhones(const std::string& path);

}  // namespace rad::speech::internal
