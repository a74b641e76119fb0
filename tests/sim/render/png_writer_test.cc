#include "rad/render/png_writer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "rad/render/offscreen_renderer.h"
#include "test_scene.h"

namespace rad::render {
namespace {

Image Gradient(int width, int height) {
  Image image;
  image.width = width;
  image.height = height;
  image.rgb.resize(static_cast<size_t>(width) * height * 3);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      uint8_t* p = image.rgb.data() + (static_cast<size_t>(y) * width + x) * 3;
      p[0] = static_cast<uint8_t>(x * 255 / (width - 1));
      p[1] = static_cast<uint8_t>(y * 255 / (height - 1));
      p[2] = static_cast<uint8_t>((x * 7 + y * 13) & 0xFF);
    }
  }
  return image;
}

// Decodes a PNG with ffmpeg, an independent reader, into top-first RGB rows.
std::string DecodeWithFfmpeg(const std::string& path) {
  return testing::RunCommand("ffmpeg -hide_banner -loglevel error -i '" + path +
                             "' -f rawvideo -pix_fmt rgb24 -");
}

TEST(PngWriterTest, AnIndependentDecoderReadsBackTheSamePixels) {
  const std::string dir = testing::ScratchDir("png_roundtrip");
  const Image image = Gradient(67, 41);  // odd sizes catch row-stride mistakes
  const std::string path = dir + "/gradient.png";
  WritePng(image, path);
  const std::string decoded = DecodeWithFfmpeg(path);
  ASSERT_EQ(decoded.size(), image.rgb.size());
  EXPECT_EQ(0, std::memcmp(decoded.data(), image.rgb.data(), decoded.size()));
  const std::string probe = testing::RunCommand(
      "ffprobe -v error -show_entries stream=width,height,codec_name -of csv=p=0 '" + path + "'");
  EXPECT_EQ(probe, "png,67,41\n");
  EXPECT_EQ(testing::FilesIn(dir), 1u) << "no temporary file is left behind";
}

TEST(PngWriterTest, RenderedStillIsWrittenTopRowFirst) {
  auto model = testing::LoadModel();
  auto data = testing::MakeData(*model);
  RenderOptions options;
  options.log = [](const std::string&) {};
  OffscreenRenderer renderer(*model, options);
  HudInfo hud{1.0, 42.0, "PAUSED", "Ouch"};
  const Image& image = renderer.Render(*data, FindCamera(DefaultCameraPresets(), "side"), &hud);
  const std::string path = testing::ScratchDir("png_still") + "/still.png";
  WritePng(image, path);
  const std::string decoded = DecodeWithFfmpeg(path);
  ASSERT_EQ(decoded.size(), image.rgb.size());
  EXPECT_EQ(0, std::memcmp(decoded.data(), image.rgb.data(), decoded.size()));
  // The red force swatch is in the file's top rows.
  const PixelRect r = HudForceSwatch(640, 480);
  const size_t at = (static_cast<size_t>(r.top + 3) * 640 + r.left + 3) * 3;
  EXPECT_GT(static_cast<uint8_t>(decoded[at]), 180);
  EXPECT_LT(static_cast<uint8_t>(decoded[at + 1]), 70);
}

TEST(PngWriterTest, UnwritablePathGivesAClearErrorAndNoFile) {
  const std::string dir = testing::ScratchDir("png_unwritable");
  std::ofstream(dir + "/plain_file") << "not a folder";
  const std::string path = dir + "/plain_file/still.png";
  try {
    WritePng(Gradient(8, 8), path);
    FAIL() << "writing under a plain file succeeded";
  } catch (const RenderError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("Not a directory"), std::string::npos) << what;
  }
  EXPECT_THROW(WritePng(Gradient(8, 8), "/nonexistent-folder/still.png"), RenderError);
  EXPECT_THROW(WritePng(Gradient(8, 8), dir), RenderError);  // a folder, not a file
  EXPECT_EQ(testing::FilesIn(dir), 1u);
}

TEST(PngWriterTest, RejectsAnInconsistentImage) {
  Image image = Gradient(8, 8);
  image.rgb.pop_back();
  EXPECT_THROW((void)EncodePng(image), RenderError);
  EXPECT_THROW((void)EncodePng(Image{}), RenderError);
}

}  // namespace
}  // namespace rad::render
