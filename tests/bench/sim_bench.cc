// BM_SimStep: one 1 ms control tick of the full dressing scene (Panda, person, sleeve, a snag
// that comes and goes) with rad's Cartesian impedance controller in the loop: Read, controller,
// Write. The counter `rtf` is simulated seconds per wall-clock second (target: 20 or more).
#include <benchmark/benchmark.h>

#include <string>

#include "rad/controller/impedance_controller.h"
#include "rad/controller/kinematics.h"
#include "rad/sim/sim_backend.h"

namespace rad::sim {
namespace {

void BM_SimStep(benchmark::State& bench) {
  SimConfig config = LoadSimConfig(std::string(RAD_MODELS_DIR) + "/scene/sim.yaml", RAD_MODELS_DIR);
  SnagConfig snag;  // a simple snag on the forearm, freed when the robot backs off
  snag.ring = 1;
  snag.trigger_progress = 0.3;
  snag.stiffness_n_per_m = 1000.0;
  snag.release = SnagRelease::kRetraction;
  config.snags = {snag};
  SimBackend sim(config);
  sim.Configure();
  sim.Start();
  const PandaKinematics kin =
      PandaKinematics::FromUrdfFile(std::string(RAD_MODELS_DIR) + "/panda.urdf");
  CartesianImpedanceController controller;
  const Keypoints& k = sim.StartKeypoints();
  const Eigen::Vector3d offset(config.cuff_offset_m[0], config.cuff_offset_m[1],
                               config.cuff_offset_m[2]);
  const Eigen::Vector3d hand = k.hand + offset;
  const Eigen::Vector3d shoulder = k.shoulder + offset;
  const double length = (shoulder - hand).norm();
  CartesianTarget target;
  target.orientation = Eigen::Quaterniond(GripperDownOrientation((shoulder - hand) / length));
  Vector7d q_rest;
  for (int j = 0; j < 7; ++j) q_rest[j] = sim.placement().robot_q[j];
  ArmState state;
  sim.Read(&state);
  controller.Reset(ImpedanceMode::kTrajectory, state.tau_J);
  long ticks = 0;
  for (auto _ : bench) {
    sim.Read(&state);
    // Hand to shoulder and back at 0.08 m/s.
    const double s = std::fmod(0.08 * state.time_s, 2.0 * length);
    target.position = hand + (shoulder - hand) * ((s < length ? s : 2.0 * length - s) / length);
    Eigen::Isometry3d tip;
    Matrix67d jac;
    const Vector7d q = ToVector(state.q);
    kin.ForwardAndJacobian(q, &tip, &jac);
    ArmCommand command;
    command.tau_J_d = controller.Compute(state.time_s, q, ToVector(state.dq), tip, jac,
                                         ToVector(state.coriolis), target, q_rest);
    if (sim.Write(command) == BackendStatus::kFault) {
      bench.SkipWithError(sim.LastError().c_str());
      break;
    }
    ++ticks;
  }
  bench.counters["rtf"] = benchmark::Counter(static_cast<double>(ticks) * sim.ControlPeriod(),
                                             benchmark::Counter::kIsRate);
  bench.counters["ncon"] = sim.data()->ncon;
  bench.counters["nv"] = sim.model()->nv;
}
BENCHMARK(BM_SimStep)->Unit(benchmark::kMicrosecond)->MinTime(5.0);

}  // namespace
}  // namespace rad::sim

BENCHMARK_MAIN();
