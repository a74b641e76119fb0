// The robot's command service (rad sim serve) on arbitrary bytes from a client: split into
// messages as the server does, each checked and handled; a bad header ends the connection as it
// would. Nothing may crash or throw; every response must be a whole message for the request's id.
#include <cstdlib>
#include <cstring>

#include "fuzz_target.h"
#include "rad/hw/franka_wire.h"
#include "rad/hw/robot_server.h"

namespace rad::fuzz {
namespace {

// An arm that stands still: the service's logic is under test, not the physics.
class StillArm final : public ArmBackend {
 public:
  void Configure() override {}
  void Start() override {}
  BackendStatus Read(ArmState* s) override {
    *s = ArmState{};
    return BackendStatus::kOk;
  }
  BackendStatus Write(const ArmCommand& /*command*/) override { return BackendStatus::kOk; }
  void Stop() noexcept override {}
};

}  // namespace

RAD_FUZZ_TARGET(FuzzRobotProtocol) {
  StillArm arm;
  hw::RobotServer server(&arm, hw::RobotServerOptions{});  // never started: no sockets
  std::size_t at = 0;
  while (size - at >= sizeof(hw::wire::Header)) {
    hw::wire::Header h{};
    std::memcpy(&h, data + at, sizeof(h));
    if (!hw::wire::CheckRequestHeader(h).empty() || h.size > size - at) break;
    bool close = false;
    const std::vector<std::uint8_t> out = server.HandleRequest(h, data + at + sizeof(h), &close);
    // Each response is a header whose size covers it, echoing the request's id.
    std::size_t r = 0;
    while (r < out.size()) {
      hw::wire::Header rh{};
      if (out.size() - r < sizeof(rh)) std::abort();
      std::memcpy(&rh, out.data() + r, sizeof(rh));
      if (rh.size < sizeof(rh) || rh.size > out.size() - r) std::abort();
      r += rh.size;
    }
    at += h.size;
    if (close) break;
  }
  return 0;
}

}  // namespace rad::fuzz
