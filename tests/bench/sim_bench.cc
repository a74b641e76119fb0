// BM_SimStep: one 1 ms control tick of the full dressing scene (Panda, person, sleeve, a snag
// that comes and goes) with rad's Cartesian impedance controller in the loop: Read, controller,
// Write. The counter `rtf` is simulated seconds per wall-clock second (target: 20 or more).
// BM_MjStepBare: MuJoCo's own mj_step on the same scene as `rad scene export` writes it, from its
// keyframe, nothing else in the loop: the floor BM_SimStep is measured against. Both run once per
// sleeve model (hoops, tube).
#include <benchmark/benchmark.h>

#include <string>

#include "rad/controller/impedance_controller.h"
#include "rad/controller/kinematics.h"
#include "rad/sim/scene_builder.h"
#include "rad/sim/sim_backend.h"

namespace rad::sim {
namespace {

SimConfig BenchConfig(const char* sleeve_model) {
  SimConfig config = LoadSimConfig(std::string(RAD_MODELS_DIR) + "/scene/sim.yaml", RAD_MODELS_DIR);
  config.sleeve.model = sleeve_model;
  return config;
}

void BM_SimStep(benchmark::State& bench, const char* sleeve_model) {
  SimConfig config = BenchConfig(sleeve_model);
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
BENCHMARK_CAPTURE(BM_SimStep, hoops, "hoops")->Unit(benchmark::kMicrosecond)->MinTime(5.0);
BENCHMARK_CAPTURE(BM_SimStep, tube, "tube")->Unit(benchmark::kMicrosecond)->MinTime(5.0);

void BM_MjStepBare(benchmark::State& bench, const char* sleeve_model) {
  const SimConfig config = BenchConfig(sleeve_model);
  ModelPtr model;
  AssembleScene(config, ResolvePosture(config), nullptr, &model);
  const mjModel* m = model.get();
  DataPtr data(mj_makeData(m));
  mjData* d = data.get();
  mj_resetDataKeyframe(m, d, 0);
  constexpr double kRestartS = 10.0;  // back to the keyframe now and then, as mujoco-testspeed
  long steps = 0;
  for (auto _ : bench) {
    if (d->time > kRestartS) mj_resetDataKeyframe(m, d, 0);
    mj_step(m, d);
    ++steps;
  }
  bench.counters["rtf"] =
      benchmark::Counter(static_cast<double>(steps) * m->opt.timestep, benchmark::Counter::kIsRate);
  bench.counters["ncon"] = d->ncon;
  bench.counters["nv"] = m->nv;
}
BENCHMARK_CAPTURE(BM_MjStepBare, hoops, "hoops")->Unit(benchmark::kMicrosecond)->MinTime(5.0);
BENCHMARK_CAPTURE(BM_MjStepBare, tube, "tube")->Unit(benchmark::kMicrosecond)->MinTime(5.0);

}  // namespace
}  // namespace rad::sim

BENCHMARK_MAIN();
