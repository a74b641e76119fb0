// One dressing trial from outside rad: the installed controller drives the installed MuJoCo
// world from the wrist to the shoulder. Prints the final state and the largest force the
// controller saw; exit 0 when the dressing completed.
#include <algorithm>
#include <cstdio>
#include <string>

#include "rad/controller/dressing_controller.h"
#include "rad/controller/kinematics.h"
#include "rad/sim/sim_backend.h"
#include "rad/sim/sim_config.h"

int main() {
  const std::string models = MODELS_DIR;
  rad::sim::SimConfig config = rad::sim::LoadSimConfig(models + "/scene/sim.yaml", models);
  config.snags.clear();
  rad::sim::SimBackend sim(config);
  sim.Configure();
  sim.Start();
  const rad::PandaKinematics kinematics =
      rad::PandaKinematics::FromUrdfFile(models + "/panda.urdf");
  rad::DressingController controller(rad::ControllerConfig{}, kinematics);
  rad::RequestQueue requests;
  rad::ArmState state;
  sim.Read(&state);
  controller.Reset(state);
  requests.Push(rad::Request::kStartDressing);
  requests.Push(rad::Request::kGarmentReady);
  double peak_n = 0.0;
  int waypoints = 0;
  while (state.time_s < 120.0) {  // [s] simulated: a dressing takes well under a minute
    sim.Read(&state);
    const rad::ArmCommand command =
        controller.Tick(state, sim.pose_source().Latest(state.time_s), &requests);
    peak_n = std::max(peak_n, controller.telemetry().force_n);
    for (const rad::Event& e : controller.events()) {
      waypoints += e.type() == rad::EventType::kWaypointReached ? 1 : 0;
    }
    controller.ClearEvents();
    if (command.motion_finished) break;
    if (sim.Write(command) == rad::BackendStatus::kFault) {
      std::fprintf(stderr, "dress: the simulator faulted: %s\n", sim.LastError().c_str());
      return 1;
    }
  }
  const std::string final_state(rad::ToString(controller.state()));
  std::printf("final state %s after %.1f s simulated, %d waypoints, peak force %.1f N\n",
              final_state.c_str(), state.time_s, waypoints, peak_n);
  return controller.state() == rad::ControllerState::kCompleted ? 0 : 1;
}
