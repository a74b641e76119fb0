#include "rad/render/png_writer.h"

#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "temp_file.h"

namespace rad::render {
namespace {

void PutU32(std::vector<uint8_t>& out, uint32_t v) {
  out.push_back(static_cast<uint8_t>(v >> 24));
  out.push_back(static_cast<uint8_t>(v >> 16));
  out.push_back(static_cast<uint8_t>(v >> 8));
  out.push_back(static_cast<uint8_t>(v));
}

// A chunk: length, type, data, and the CRC-32 of type and data.
void PutChunk(std::vector<uint8_t>& out, const char type[4], const uint8_t* data, size_t size) {
  PutU32(out, static_cast<uint32_t>(size));
  const size_t type_at = out.size();
  out.insert(out.end(), type, type + 4);
  if (size > 0) out.insert(out.end(), data, data + size);
  const uLong crc = crc32(0L, out.data() + type_at, static_cast<uInt>(size + 4));
  PutU32(out, static_cast<uint32_t>(crc));
}

}  // namespace

std::vector<uint8_t> EncodePng(const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<size_t>(image.width) * image.height * 3) {
    throw RenderError("cannot encode a PNG from an empty or inconsistent image (" +
                      std::to_string(image.width) + "x" + std::to_string(image.height) + ", " +
                      std::to_string(image.rgb.size()) + " bytes)");
  }
  // Each row is stored with the "Sub" filter (byte minus the byte one pixel left): renders have
  // smooth gradients that this makes compress several times better than no filter.
  const size_t row = static_cast<size_t>(image.width) * 3;
  std::vector<uint8_t> filtered((row + 1) * image.height);
  for (int y = 0; y < image.height; ++y) {
    const uint8_t* src = image.rgb.data() + row * y;
    uint8_t* dst = filtered.data() + (row + 1) * y;
    dst[0] = 1;
    for (size_t i = 0; i < row; ++i) {
      dst[1 + i] = static_cast<uint8_t>(src[i] - (i >= 3 ? src[i - 3] : 0));
    }
  }
  uLongf packed_size = compressBound(static_cast<uLong>(filtered.size()));
  std::vector<uint8_t> packed(packed_size);
  if (compress2(packed.data(), &packed_size, filtered.data(), static_cast<uLong>(filtered.size()),
                6) != Z_OK) {
    throw RenderError("zlib failed to compress a PNG image");
  }

  std::vector<uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::vector<uint8_t> header;
  PutU32(header, static_cast<uint32_t>(image.width));
  PutU32(header, static_cast<uint32_t>(image.height));
  header.insert(header.end(),
                {8, 2, 0, 0, 0});  // 8 bits, truecolour, deflate, filters, no interlace
  PutChunk(out, "IHDR", header.data(), header.size());
  PutChunk(out, "IDAT", packed.data(), packed_size);
  PutChunk(out, "IEND", nullptr, 0);
  return out;
}

void WritePng(const Image& image, const std::string& path) {
  const std::vector<uint8_t> bytes = EncodePng(image);
  int fd = -1;
  const std::string temp = CreateTempBeside(path, &fd);
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = errno;
      ::close(fd);
      std::remove(temp.c_str());
      throw RenderError("cannot write '" + path + "' (" + std::strerror(error) + ")");
    }
    done += static_cast<size_t>(n);
  }
  if (::close(fd) != 0) {
    const int error = errno;
    std::remove(temp.c_str());
    throw RenderError("cannot write '" + path + "' (" + std::strerror(error) + ")");
  }
  CommitTemp(temp, path);
}

}  // namespace rad::render
