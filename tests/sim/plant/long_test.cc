// Long-running checks (ctest -L long).
#include <cstdio>

#include "dressing_util.h"

namespace rad::sim::testing {
namespace {

class Long : public MujocoTest {};

TEST_F(Long, HundredSecondsWithoutNanOrWarning) { Endurance(100.0); }

// The tube on the neutral arm with no snag, 20 seeds (sensor noise and dropouts): the armhole
// reaches the shoulder, the hand is through the cuff, the felt force stays in the normal band.
TEST_F(Long, TubeGoesOnToTheShoulderInTheNormalBandOverTwentySeeds) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const TubeDressing r = DressWithTube(seed);
    std::printf("seed %2d: peak %.2f N, progress %.3f, armhole %.3f m, cuff %.3f m of %.3f m\n",
                static_cast<int>(seed), r.peak_n, r.final_progress, r.armhole_arc_m, r.cuff_arc_m,
                r.path_m);
    EXPECT_LT(r.peak_n, 15.0) << "seed " << seed;
    EXPECT_GT(r.final_progress, 0.97) << "seed " << seed;
    EXPECT_GT(r.armhole_arc_m, r.path_m - 0.08) << "seed " << seed;
    EXPECT_GT(r.cuff_arc_m, -0.02) << "seed " << seed;  // the fingers are out of the cuff
    EXPECT_EQ(r.warnings, 0) << "seed " << seed;
  }
}

}  // namespace
}  // namespace rad::sim::testing
