// Long-running checks (ctest -L long).
#include "dressing_util.h"

namespace rad::sim::testing {
namespace {

class Long : public MujocoTest {};

TEST_F(Long, HundredSecondsWithoutNanOrWarning) { Endurance(100.0); }

}  // namespace
}  // namespace rad::sim::testing
