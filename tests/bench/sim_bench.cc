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

// Collision work, counted rather than timed (deterministic, unlike this VM's clock): geom pairs
// that reach the geom-by-geom filter, and pairs handed to a narrow-phase function.
long g_filtered_pairs = 0;
long g_narrow_calls = 0;
mjfCollision g_narrow[mjNGEOMTYPES][mjNGEOMTYPES] = {};

// MuJoCo's own contype/conaffinity test, counted.
int CountingFilter(const mjModel* m, mjData* /*d*/, int g1, int g2) {
  ++g_filtered_pairs;
  return (m->geom_contype[g1] & m->geom_conaffinity[g2]) == 0 &&
         (m->geom_contype[g2] & m->geom_conaffinity[g1]) == 0;
}

int CountingNarrow(const mjModel* m, const mjData* d, mjContact* con, int g1, int g2,
                   mjtNum margin) {
  ++g_narrow_calls;
  return g_narrow[m->geom_type[g1]][m->geom_type[g2]](m, d, con, g1, g2, margin);
}

// Installs the counters for the lifetime of the object.
class CollisionCounters {
 public:
  CollisionCounters() {
    for (int a = 0; a < mjNGEOMTYPES; ++a) {
      for (int b = 0; b < mjNGEOMTYPES; ++b) {
        g_narrow[a][b] = mjCOLLISIONFUNC[a][b];
        if (g_narrow[a][b] != nullptr) mjCOLLISIONFUNC[a][b] = CountingNarrow;
      }
    }
    mjcb_contactfilter = CountingFilter;
    g_filtered_pairs = 0;
    g_narrow_calls = 0;
  }
  ~CollisionCounters() {
    for (int a = 0; a < mjNGEOMTYPES; ++a) {
      for (int b = 0; b < mjNGEOMTYPES; ++b) mjCOLLISIONFUNC[a][b] = g_narrow[a][b];
    }
    mjcb_contactfilter = nullptr;
  }
  CollisionCounters(const CollisionCounters&) = delete;
  CollisionCounters& operator=(const CollisionCounters&) = delete;
};

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// One closed-loop episode: a copy of the compiled model, the state it started from, and the
// inputs (ctrl, qfrc_applied, xfrc_applied) of every step; the error, if the loop faulted.
struct Recording {
  std::unique_ptr<mjModel, ModelDeleter> model;
  std::unique_ptr<mjData, DataDeleter> start;
  std::vector<mjtNum> inputs;
  std::vector<mjtNum> end_qpos;
  int nin = 0;  // inputs per step
  std::string error;
  [[nodiscard]] std::size_t steps() const { return nin > 0 ? inputs.size() / nin : 0; }
  // Sets step i's inputs on d.
  void Apply(std::size_t i, mjData* d) const {
    const mjModel* m = model.get();
    const mjtNum* in = inputs.data() + i * nin;
    mju_copy(d->ctrl, in, m->nu);
    mju_copy(d->qfrc_applied, in + m->nu, m->nv);
    mju_copy(d->xfrc_applied, in + m->nu + m->nv, 6 * m->nbody);
  }
};

Recording RecordEpisode(const SimConfig& config) {
  Recording r;
  Episode episode(config);
  const mjModel* sm = episode.sim().model();
  if (sm->opt.timestep != episode.sim().ControlPeriod()) {
    r.error = "the replay assumes one physics step per control tick";
    return r;
  }
  r.model.reset(mj_copyModel(nullptr, sm));
  const mjModel* m = r.model.get();
  r.start.reset(mj_makeData(m));
  mj_copyData(r.start.get(), m, episode.sim().data());
  r.nin = m->nu + m->nv + 6 * m->nbody;
  while (!episode.Done()) {
    if (!episode.Tick()) {
      r.error = episode.error();
      return r;
    }
    const mjData* sd = episode.sim().data();
    r.inputs.insert(r.inputs.end(), sd->ctrl, sd->ctrl + m->nu);
    r.inputs.insert(r.inputs.end(), sd->qfrc_applied, sd->qfrc_applied + m->nv);
    r.inputs.insert(r.inputs.end(), sd->xfrc_applied, sd->xfrc_applied + 6 * m->nbody);
  }
  r.end_qpos.assign(episode.sim().data()->qpos, episode.sim().data()->qpos + m->nq);
  return r;
}

void BM_MjStepReplay(benchmark::State& bench, const char* sleeve_model) {
  const Recording rec = RecordEpisode(BenchConfig(sleeve_model));
  if (!rec.error.empty()) return bench.SkipWithError(rec.error.c_str());
  const mjModel* m = rec.model.get();
  const std::size_t steps = rec.steps();
  std::unique_ptr<mjData, DataDeleter> data(mj_makeData(m));
  mjData* d = data.get();
  mj_copyData(d, m, rec.start.get());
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
        for (int k = 0; k < m->nq; ++k) {
          drift = std::max(drift, std::abs(d->qpos[k] - rec.end_qpos[k]));
        }
      }
      mj_copyData(d, m, rec.start.get());
      i = 0;
    }
    rec.Apply(i, d);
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

// The collision work of one replayed episode, per step: geom pairs that reach MuJoCo's
// geom-by-geom filter (`pairs`) and pairs it hands to a narrow-phase function (`narrow`), and
// the contacts found. Counts, not times, so a change of collision shapes can be judged on this
// noisy VM; the time per step is BM_MjStepReplay's.
void BM_CollisionWork(benchmark::State& bench, const char* sleeve_model) {
  const Recording rec = RecordEpisode(BenchConfig(sleeve_model));
  if (!rec.error.empty()) return bench.SkipWithError(rec.error.c_str());
  const mjModel* m = rec.model.get();
  std::unique_ptr<mjData, DataDeleter> data(mj_makeData(m));
  double contacts = 0.0;
  long steps = 0;
  const CollisionCounters counters;
  for (auto _ : bench) {
    mj_copyData(data.get(), m, rec.start.get());
    for (std::size_t i = 0; i < rec.steps(); ++i) {
      rec.Apply(i, data.get());
      mj_step(m, data.get());
      contacts += data->ncon;
      ++steps;
    }
  }
  const double n = static_cast<double>(std::max(1L, steps));
  bench.counters["pairs"] = static_cast<double>(g_filtered_pairs) / n;
  bench.counters["narrow"] = static_cast<double>(g_narrow_calls) / n;
  bench.counters["ncon"] = contacts / n;
}
BENCHMARK_CAPTURE(BM_CollisionWork, hoops, "hoops")->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_CollisionWork, tube, "tube")->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace rad::sim

BENCHMARK_MAIN();
