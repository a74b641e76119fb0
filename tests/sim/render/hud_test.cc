#include "rad/render/hud.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rad::render {
namespace {

TEST(HudTest, ForceBandsSplitAt15And35Newtons) {
  EXPECT_EQ(ClassifyForce(0.0), ForceBand::kSafe);
  EXPECT_EQ(ClassifyForce(15.0), ForceBand::kSafe);
  EXPECT_EQ(ClassifyForce(15.001), ForceBand::kPotential);
  EXPECT_EQ(ClassifyForce(35.0), ForceBand::kPotential);
  EXPECT_EQ(ClassifyForce(35.001), ForceBand::kSevere);
  EXPECT_EQ(ClassifyForce(NAN), ForceBand::kSevere);
}

TEST(HudTest, BandColoursAreGreenAmberRed) {
  const auto green = BandColour(ForceBand::kSafe);
  const auto amber = BandColour(ForceBand::kPotential);
  const auto red = BandColour(ForceBand::kSevere);
  EXPECT_GT(green[1], green[0]);
  EXPECT_GT(amber[0], 0.9f);
  EXPECT_GT(amber[1], 0.5f);
  EXPECT_LT(amber[2], 0.1f);
  EXPECT_GT(red[0], 0.8f);
  EXPECT_LT(red[1], 0.2f);
}

TEST(HudTest, SwatchSitsInsideTheTopRightCorner) {
  const PixelRect r = HudForceSwatch(640, 480);
  EXPECT_GT(r.left, 320);
  EXPECT_LE(r.left + r.width, 640);
  EXPECT_GE(r.top, 0);
  EXPECT_LT(r.top + r.height, 100);
  EXPECT_GT(r.width * r.height, 1000);
}

TEST(HudTest, PrintableKeepsAsciiAndMarksOtherCodePoints) {
  EXPECT_EQ(HudPrintable("It hurts!"), "It hurts!");
  EXPECT_EQ(HudPrintable("caf\xc3\xa9 \xe2\x9c\x93"), "caf? ?");  // é and a check mark
  EXPECT_EQ(HudPrintable("a\tb\nc"), "a b c");
  EXPECT_LE(HudPrintable(std::string(1000, 'x')).size(), 240u);
}

}  // namespace
}  // namespace rad::render
