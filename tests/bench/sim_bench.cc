// BM_SimStep: one 1 ms control tick of the full dressing scene (Panda, person, sleeve, a snag
// that comes and goes) with rad's Cartesian impedance controller in the loop: Read, controller,
// Write. The counter `rtf` is simulated seconds per wall-clock second (target: 20 or more).
// BM_MjStepReplay: the physics floor under it: MuJoCo's own mj_step on the same compiled scene,
// from the same state, fed the inputs (ctrl, applied joint and body forces) that the closed loop
// recorded, so it steps through the same contacts; nothing else in the loop. Both repeat one
// 20 s episode (hand to shoulder and back) and run once per sleeve model (hoops, tube).
// RAD_BENCH_SIM_CONFIG=path/sim.yaml measures another scene instead of models/scene/sim.yaml.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "rad/controller/impedance_controller.h"
#include "rad/controller/kinematics.h"
#include "rad/sim/scene_builder.h"
#include "rad/sim/sim_backend.h"

namespace rad::sim {
namespace {

constexpr double kEpisodeS = 20.0;  // simulated time before the episode starts over [s]
constexpr double kSpeedMps = 0.08;  // along the arm, both ways [m/s]

SimConfig BenchConfig(const char* sleeve_model) {
  const char* path = std::getenv("RAD_BENCH_SIM_CONFIG");
  SimConfig config = LoadSimConfig(
      path != nullptr ? std::string(path) : std::string(RAD_MODELS_DIR) + "/scene/sim.yaml",
      RAD_MODELS_DIR);
  config.sleeve.model = sleeve_model;
  SnagConfig snag;  // a simple snag on the forearm, freed when the robot backs off
  snag.ring = 1;
  snag.trigger_progress = 0.3;
  snag.stiffness_n_per_m = 1000.0;
  snag.release = SnagRelease::kRetraction;
  config.snags = {snag};
  return config;
}

// The backend and the controller of one episode, started.
class Episode {
 public:
  explicit Episode(const SimConfig& config)
      : sim_(config),
        kin_(PandaKinematics::FromUrdfFile(std::string(RAD_MODELS_DIR) + "/panda.urdf")) {
    sim_.Configure();
    sim_.Start();
    const Keypoints& k = sim_.StartKeypoints();
    const Eigen::Vector3d offset(config.cuff_offset_m[0], config.cuff_offset_m[1],
                                 config.cuff_offset_m[2]);
    hand_ = k.hand + offset;
    const Eigen::Vector3d shoulder = k.shoulder + offset;
    length_m_ = (shoulder - hand_).norm();
    dir_ = (shoulder - hand_) / length_m_;
    target_.orientation = Eigen::Quaterniond(GripperDownOrientation(dir_));
    for (int j = 0; j < 7; ++j) q_rest_[j] = sim_.placement().robot_q[j];
    sim_.Read(&state_);
    start_time_s_ = state_.time_s;
    controller_.Reset(ImpedanceMode::kTrajectory, state_.tau_J);
  }

  // One control tick; false on a fault (the message in error()).
  bool Tick() {
    sim_.Read(&state_);
    const double s = std::fmod(kSpeedMps * (state_.time_s - start_time_s_), 2.0 * length_m_);
    target_.position = hand_ + dir_ * (s < length_m_ ? s : 2.0 * length_m_ - s);
    Eigen::Isometry3d tip;
    Matrix67d jac;
    const Vector7d q = ToVector(state_.q);
    kin_.ForwardAndJacobian(q, &tip, &jac);
    ArmCommand command;
    command.tau_J_d = controller_.Compute(state_.time_s, q, ToVector(state_.dq), tip, jac,
                                          ToVector(state_.coriolis), target_, q_rest_);
    return sim_.Write(command) != BackendStatus::kFault;
  }

  [[nodiscard]] bool Done() const { return state_.time_s - start_time_s_ >= kEpisodeS; }
  [[nodiscard]] std::string error() const { return sim_.LastError(); }
  [[nodiscard]] const SimBackend& sim() const { return sim_; }

 private:
  SimBackend sim_;
  PandaKinematics kin_;
  CartesianImpedanceController controller_;
  CartesianTarget target_;
  ArmState state_;
  Vector7d q_rest_;
  Eigen::Vector3d hand_;
  Eigen::Vector3d dir_;
  double length_m_ = 1.0;
  double start_time_s_ = 0.0;
};

void BM_SimStep(benchmark::State& bench, const char* sleeve_model) {
  const SimConfig config = BenchConfig(sleeve_model);
  auto episode = std::make_unique<Episode>(config);
  long ticks = 0;
  for (auto _ : bench) {
    if (episode->Done()) {
      bench.PauseTiming();  // once per 20,000 ticks
      episode = std::make_unique<Episode>(config);
      bench.ResumeTiming();
    }
    if (!episode->Tick()) {
      bench.SkipWithError(episode->error().c_str());
      break;
    }
    ++ticks;
  }
  const SimBackend& sim = episode->sim();
  bench.counters["rtf"] = benchmark::Counter(static_cast<double>(ticks) * sim.ControlPeriod(),
                                             benchmark::Counter::kIsRate);
  bench.counters["ncon"] = sim.data()->ncon;
  bench.counters["nv"] = sim.model()->nv;
}
BENCHMARK_CAPTURE(BM_SimStep, hoops, "hoops")->Unit(benchmark::kMicrosecond)->MinTime(5.0);
BENCHMARK_CAPTURE(BM_SimStep, tube, "tube")->Unit(benchmark::kMicrosecond)->MinTime(5.0);

// MuJoCo fills mjData::timer only when given a clock; microseconds, so the counters read in µs.
mjtNum MicrosecondClock() {
  return std::chrono::duration<mjtNum, std::micro>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

void BM_MjStepReplay(benchmark::State& bench, const char* sleeve_model) {
  const SimConfig config = BenchConfig(sleeve_model);
  // Record one closed-loop episode's inputs, step by step, from a copy of its start.
  Episode episode(config);
  const mjModel* sm = episode.sim().model();
  if (sm->opt.timestep != episode.sim().ControlPeriod()) {
    bench.SkipWithError("the replay assumes one physics step per control tick");
    return;
  }
  std::unique_ptr<mjModel, ModelDeleter> model(mj_copyModel(nullptr, sm));
  const mjModel* m = model.get();
  std::unique_ptr<mjData, DataDeleter> start(mj_makeData(m));
  mj_copyData(start.get(), m, episode.sim().data());
  const int nin = m->nu + m->nv + 6 * m->nbody;
  std::vector<mjtNum> inputs;
  while (!episode.Done()) {
    if (!episode.Tick()) {
      bench.SkipWithError(episode.error().c_str());
      return;
    }
    const mjData* sd = episode.sim().data();
    inputs.insert(inputs.end(), sd->ctrl, sd->ctrl + m->nu);
    inputs.insert(inputs.end(), sd->qfrc_applied, sd->qfrc_applied + m->nv);
    inputs.insert(inputs.end(), sd->xfrc_applied, sd->xfrc_applied + 6 * m->nbody);
  }
  const std::size_t steps = inputs.size() / nin;
  std::vector<mjtNum> end_qpos(episode.sim().data()->qpos, episode.sim().data()->qpos + m->nq);
  std::unique_ptr<mjData, DataDeleter> data(mj_makeData(m));
  mjData* d = data.get();
  mj_copyData(d, m, start.get());
  mjcb_time = MicrosecondClock;
  std::size_t i = 0;
  long total = 0;
  double iterations = 0.0;  // solver iterations, summed over the steps
  double rows = 0.0;        // constraint rows, summed over the steps
  double drift = -1.0;      // largest |qpos| difference from the closed loop's at the episode's end
  for (auto _ : bench) {
    if (i == steps) {
      if (drift < 0.0) {
        drift = 0.0;
        for (int k = 0; k < m->nq; ++k) drift = std::max(drift, std::abs(d->qpos[k] - end_qpos[k]));
      }
      mj_copyData(d, m, start.get());
      i = 0;
    }
    const mjtNum* in = inputs.data() + i * nin;
    mju_copy(d->ctrl, in, m->nu);
    mju_copy(d->qfrc_applied, in + m->nu, m->nv);
    mju_copy(d->xfrc_applied, in + m->nu + m->nv, 6 * m->nbody);
    mj_step(m, d);
    iterations += d->solver_iter;
    rows += d->nefc;
    ++i;
    ++total;
  }
  bench.counters["rtf"] =
      benchmark::Counter(static_cast<double>(total) * m->opt.timestep, benchmark::Counter::kIsRate);
  bench.counters["ncon"] = d->ncon;
  bench.counters["nv"] = m->nv;
  bench.counters["drift"] = drift;
  bench.counters["iter"] = iterations / static_cast<double>(std::max(1L, total));
  bench.counters["nefc"] = rows / static_cast<double>(std::max(1L, total));
  // Where a step's time goes, by MuJoCo's own stages [µs per step] (the last episode's steps).
  const auto per_step = [&](mjtTimer t) {
    return d->timer[t].number > 0 ? d->timer[t].duration / d->timer[t].number : 0.0;
  };
  bench.counters["us_inertia"] = per_step(mjTIMER_POS_INERTIA);
  bench.counters["us_collision"] = per_step(mjTIMER_POS_COLLISION);
  bench.counters["us_make"] = per_step(mjTIMER_POS_MAKE);
  bench.counters["us_project"] = per_step(mjTIMER_POS_PROJECT);
  bench.counters["us_solver"] = per_step(mjTIMER_CONSTRAINT);
  mjcb_time = nullptr;
}
BENCHMARK_CAPTURE(BM_MjStepReplay, hoops, "hoops")->Unit(benchmark::kMicrosecond)->MinTime(5.0);
BENCHMARK_CAPTURE(BM_MjStepReplay, tube, "tube")->Unit(benchmark::kMicrosecond)->MinTime(5.0);

}  // namespace
}  // namespace rad::sim

BENCHMARK_MAIN();
