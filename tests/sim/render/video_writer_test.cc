#include "rad/render/video_writer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "rad/render/clip_recorder.h"
#include "test_scene.h"

namespace rad::render {
namespace {

Image Grey(int width, int height, uint8_t level) {
  Image image;
  image.width = width;
  image.height = height;
  image.rgb.assign(static_cast<size_t>(width) * height * 3, level);
  return image;
}

TEST(VideoWriterTest, TwoSecondClipIsAValidH264Mp4) {
  auto model = testing::LoadModel();
  auto data = testing::MakeData(*model);
  const std::string dir = testing::ScratchDir("video_clip");
  const std::string path = dir + "/clip.mp4";
  ClipOptions options;
  options.render.log = [](const std::string&) {};
  options.camera = FindCamera(DefaultCameraPresets(), "side");
  ClipRecorder recorder(*model, path, options);
  HudInfo hud{0.0, 0.0, "DRESSING", "Robot: I am starting now."};
  while (data->time < 2.0 - 1e-9) {
    mj_step(model.get(), data.get());
    hud.time_s = data->time;
    hud.force_n = 20.0 * data->time;  // crosses both bands during the clip
    recorder.Capture(*data, &hud);
    ASSERT_FALSE(std::filesystem::exists(path)) << "the final name appears only when finished";
  }
  recorder.Finish();
  EXPECT_EQ(recorder.frames(), 61);  // 0 to 2 s inclusive at 30 fps
  testing::ExpectNoWarnings(*data);

  const std::string probe = testing::RunCommand(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,width,height,pix_fmt,nb_read_frames,r_frame_rate -of "
      "default=noprint_wrappers=1 '" +
      path + "'");
  EXPECT_NE(probe.find("codec_name=h264"), std::string::npos) << probe;
  EXPECT_NE(probe.find("width=640"), std::string::npos) << probe;
  EXPECT_NE(probe.find("height=480"), std::string::npos) << probe;
  EXPECT_NE(probe.find("pix_fmt=yuv420p"), std::string::npos) << probe;
  EXPECT_NE(probe.find("r_frame_rate=30/1"), std::string::npos) << probe;
  EXPECT_NE(probe.find("nb_read_frames=61"), std::string::npos) << probe;
  const double duration = std::stod(testing::RunCommand(
      "ffprobe -v error -show_entries format=duration -of csv=p=0 '" + path + "'"));
  EXPECT_NEAR(duration, 2.0, 0.05);
  EXPECT_EQ(testing::FilesIn(dir), 1u) << "the temporary file was renamed, not copied";
}

TEST(VideoWriterTest, UnwritableFolderGivesAClearErrorAndNoFile) {
  const std::string dir = testing::ScratchDir("video_unwritable");
  std::ofstream(dir + "/plain_file") << "not a folder";
  const std::string path = dir + "/plain_file/clip.mp4";
  try {
    VideoWriter writer(path, VideoOptions{});
    FAIL() << "a video under a plain file was started";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_EQ(testing::FilesIn(dir), 1u);
}

TEST(VideoWriterTest, MissingFfmpegIsNamedWithTheFix) {
  VideoOptions options;
  options.ffmpeg = "ffmpeg-that-is-not-installed";
  try {
    VideoWriter writer(testing::ScratchDir("video_missing") + "/clip.mp4", options);
    FAIL();
  } catch (const RenderError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("ffmpeg-that-is-not-installed"), std::string::npos) << what;
    EXPECT_NE(what.find("apt-get install ffmpeg"), std::string::npos) << what;
  }
}

TEST(VideoWriterTest, FailingEncoderLeavesNoFile) {
  const std::string dir = testing::ScratchDir("video_failing");
  VideoOptions options;
  options.width = 64;
  options.height = 48;
  options.ffmpeg = "/bin/false";  // exits 1 at once, as a broken encoder would
  const std::string path = dir + "/clip.mp4";
  EXPECT_THROW(
      {
        VideoWriter writer(path, options);
        for (int i = 0; i < 200; ++i) writer.AddFrame(Grey(64, 48, 100));
        writer.Finish();
      },
      RenderError);
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_EQ(testing::FilesIn(dir), 0u) << "the temporary file was removed";
}

TEST(VideoWriterTest, AbandonedClipLeavesNoFile) {
  const std::string dir = testing::ScratchDir("video_abandoned");
  VideoOptions options;
  options.width = 64;
  options.height = 48;
  {
    VideoWriter writer(dir + "/clip.mp4", options);
    writer.AddFrame(Grey(64, 48, 100));
    EXPECT_THROW(writer.AddFrame(Grey(32, 48, 100)), RenderError);  // wrong size
  }
  EXPECT_EQ(testing::FilesIn(dir), 0u);
}

TEST(VideoWriterTest, EmptyClipAndBadOptionsAreRejected) {
  const std::string dir = testing::ScratchDir("video_options");
  VideoOptions odd;
  odd.width = 641;
  EXPECT_THROW(VideoWriter(dir + "/odd.mp4", odd), RenderError);
  VideoOptions small;
  small.width = 64;
  small.height = 48;
  {
    VideoWriter writer(dir + "/empty.mp4", small);
    EXPECT_THROW(writer.Finish(), RenderError);
  }
  EXPECT_EQ(testing::FilesIn(dir), 0u);
}

TEST(VideoWriterTest, FindProgramSearchesPath) {
  EXPECT_FALSE(FindProgram("ffmpeg").empty());
  EXPECT_EQ(FindProgram("/bin/sh"), "/bin/sh");
  EXPECT_TRUE(FindProgram("no-such-program-here").empty());
  const std::string plain = testing::ScratchDir("find_program") + "/plain";
  std::ofstream(plain) << "echo";
  EXPECT_TRUE(FindProgram(plain).empty());  // not executable
}

}  // namespace
}  // namespace rad::render
