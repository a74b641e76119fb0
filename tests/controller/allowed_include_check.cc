// Must compile: the control case of controller_cannot_include_mujoco. The same flags as the
// forbidden check build a source that uses what the controller may use, so a failure of the
// forbidden check can only come from the poisoned name.
#include <Eigen/Core>

#include "rad/controller/events.h"

int AllowedCheck() { return static_cast<int>(Eigen::Vector3d::Zero().size()) + rad::kNumRequests; }
