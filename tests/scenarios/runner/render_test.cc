// Renders of one short trial: --render stills gives non-blank PNGs, --render video a valid MP4
// (checked with ffprobe).
#include <gtest/gtest.h>
#include <zlib.h>

#include <set>

#include "rad_cli.h"

namespace rad::test {
namespace {

std::uint32_t BigEndian(const std::string& s, std::size_t at) {
  return (static_cast<std::uint32_t>(static_cast<unsigned char>(s[at])) << 24) |
         (static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 1])) << 16) |
         (static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 2])) << 8) |
         static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 3]));
}

// Decodes an 8-bit RGB or RGBA PNG (no interlace) into its pixels' bytes; empty on failure.
std::vector<unsigned char> DecodePng(const std::string& png, int* width, int* height, int* bpp) {
  if (png.size() < 33 || png.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return {};
  std::string idat;
  int color = -1;
  for (std::size_t at = 8; at + 8 <= png.size();) {
    const std::uint32_t len = BigEndian(png, at);
    const std::string type = png.substr(at + 4, 4);
    if (type == "IHDR") {
      *width = static_cast<int>(BigEndian(png, at + 8));
      *height = static_cast<int>(BigEndian(png, at + 12));
      color = static_cast<unsigned char>(png[at + 17]);
      if (png[at + 16] != 8 || png[at + 20] != 0) return {};
    } else if (type == "IDAT") {
      idat += png.substr(at + 8, len);
    }
    at += 12 + len;
  }
  *bpp = color == 2 ? 3 : color == 6 ? 4 : 0;
  if (*bpp == 0 || *width <= 0 || *height <= 0) return {};
  const std::size_t stride = static_cast<std::size_t>(*width) * *bpp;
  std::vector<unsigned char> raw((stride + 1) * *height);
  uLongf size = raw.size();
  if (uncompress(raw.data(), &size, reinterpret_cast<const Bytef*>(idat.data()), idat.size()) !=
          Z_OK ||
      size != raw.size()) {
    return {};
  }
  std::vector<unsigned char> px(stride * *height);
  for (int y = 0; y < *height; ++y) {
    const unsigned char filter = raw[y * (stride + 1)];
    const unsigned char* in = &raw[y * (stride + 1) + 1];
    unsigned char* row = &px[y * stride];
    const unsigned char* up = y > 0 ? &px[(y - 1) * stride] : nullptr;
    for (std::size_t x = 0; x < stride; ++x) {
      const int a = x >= static_cast<std::size_t>(*bpp) ? row[x - *bpp] : 0;
      const int b = up ? up[x] : 0;
      const int c = up && x >= static_cast<std::size_t>(*bpp) ? up[x - *bpp] : 0;
      int v = in[x];
      switch (filter) {
        case 1:
          v += a;
          break;
        case 2:
          v += b;
          break;
        case 3:
          v += (a + b) / 2;
          break;
        case 4: {
          const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
          v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
          break;
        }
        default:
          break;
      }
      row[x] = static_cast<unsigned char>(v);
    }
  }
  return px;
}

TEST(Render, StillsAreNonBlankPngs) {
  const fs::path out = Scratch("render_stills");
  const auto r = RunRad("run " + DataFile("e2e_pain.yaml") + " --render stills --out '" +
                        out.string() + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const fs::path stills = out / "e2e_pain" / "pain_abort" / "stills";
  ASSERT_TRUE(fs::is_directory(stills)) << r.output;
  int count = 0;
  for (const auto& e : fs::directory_iterator(stills)) {
    if (e.path().extension() != ".png") continue;
    ++count;
    int w = 0, h = 0, bpp = 0;
    const auto px = DecodePng(ReadFile(e.path()), &w, &h, &bpp);
    ASSERT_FALSE(px.empty()) << e.path() << " is not a PNG this test can read";
    EXPECT_GE(w, 160);
    EXPECT_GE(h, 120);
    // Non-blank: many distinct colours, and a spread of brightness.
    std::set<std::uint32_t> colours;
    int lo = 255, hi = 0;
    for (std::size_t i = 0; i + 2 < px.size(); i += bpp) {
      colours.insert(px[i] << 16 | px[i + 1] << 8 | px[i + 2]);
      const int luma = (px[i] * 3 + px[i + 1] * 6 + px[i + 2]) / 10;
      lo = std::min(lo, luma);
      hi = std::max(hi, luma);
    }
    EXPECT_GT(colours.size(), 100u) << e.path();
    EXPECT_GT(hi - lo, 64) << e.path();
  }
  // The trial's key events (waypoints, abort, safe pose, home, the terminal state) each get one.
  EXPECT_GE(count, 3);
}

TEST(Render, VideoIsAValidMp4) {
  if (std::system("command -v ffprobe > /dev/null 2>&1") != 0) GTEST_SKIP() << "no ffprobe";
  const fs::path out = Scratch("render_video");
  const auto r = RunRad("run " + DataFile("e2e_pain.yaml") + " --render video --out '" +
                        out.string() + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const fs::path mp4 = out / "e2e_pain" / "pain_abort" / "video.mp4";
  ASSERT_TRUE(fs::is_regular_file(mp4)) << r.output;
  const fs::path probe = out / "probe.txt";
  const std::string cmd =
      "ffprobe -v error -select_streams v:0 -count_packets -show_entries "
      "stream=codec_name,width,height,nb_read_packets:format=duration -of default=nw=1 '" +
      mp4.string() + "' > '" + probe.string() + "' 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << ReadFile(probe);
  const std::string info = ReadFile(probe);
  EXPECT_NE(info.find("codec_name=h264"), std::string::npos) << info;
  const auto field = [&](const std::string& key) {
    const auto p = info.find(key + "=");
    return p == std::string::npos ? -1.0 : std::atof(info.c_str() + p + key.size() + 1);
  };
  EXPECT_GT(field("width"), 0);
  EXPECT_GT(field("nb_read_packets"), 10);
  // The video lasts about as long as the trial logged.
  const double trial_s = ReadJson(out / "e2e_pain" / "pain_abort" / "summary.json")["duration_s"];
  EXPECT_NEAR(field("duration"), trial_s, 0.1 * trial_s + 1.0) << info;
}

}  // namespace
}  // namespace rad::test
