#include "rad/runner/realtime_trial.h"

#include <array>
#include <chrono>

#include "rad/controller/dressing_controller.h"
#include "rad/dialogue/dialogue_manager.h"
#include "rad/hw/hil.h"
#include "rad/hw/realtime_loop.h"
#include "rad/scenarios/participant.h"
#include "rad/sim/sim_backend.h"

namespace rad::runner {

namespace {

constexpr int kMaxSnags = 32;  // snags the real-time side reports per sample

// What the participant does to the world, handed to the control thread.
struct WorldCommand {
  enum class Kind : std::uint8_t { kReleaseSnag, kEmergencyStop } kind = Kind::kReleaseSnag;
  int snag = -1;
};

// What the control thread reports to the participant and the recorder, every sample period.
struct WorldSample {
  double time_s = 0.0;
  double progress = 0.0;
  int holding = -1;
  scenarios::TimeSample sample_head;  // filled without the tension vector
  std::array<double, kMaxSnags> tensions{};
};

// Runs on the control thread after each tick: applies the participant's actions to the world,
// lets light snags slip, finds the snag holding the fabric, and samples the trial. Allocation-free.
class WorldObserver final : public hw::TickObserver {
 public:
  WorldObserver(sim::SimBackend* sim, const DressingController* controller,
                const scenarios::TrialSpec* trial, double sample_period_s)
      : sim_(sim), controller_(controller), trial_(trial), period_(sample_period_s) {}

  void AfterTick(const ArmState& state, const ArmCommand& /*command*/) noexcept override {
    WorldCommand c;
    while (commands.Pop(&c)) {
      if (c.kind == WorldCommand::Kind::kEmergencyStop) {
        sim_->PressEmergencyStop();
      } else if (c.snag >= 0 && c.snag < sim_->SnagCount()) {
        sim_->ReleaseSnag(c.snag);
      }
    }
    int holding = -1;
    double best = 0.0;
    const int n = std::min(sim_->SnagCount(), kMaxSnags);
    for (int i = 0; i < n; ++i) {
      const sim::SnagStatus& st = sim_->Snag(i);
      if (!st.active || st.tension_n <= 0.0) continue;
      const double breakaway = trial_->snags[i].breakaway_n;
      const double score = st.tension_n + (breakaway > 0.0 ? 0.0 : 1e6);
      if (score > best) {
        best = score;
        holding = i;
      }
      if (breakaway > 0.0 && st.tension_n >= breakaway) sim_->ReleaseSnag(i);
    }
    if (state.time_s + 1e-9 < next_sample_) return;
    next_sample_ += period_;
    WorldSample w;
    w.time_s = state.time_s;
    w.progress = sim_->PathProgress();
    w.holding = holding;
    const auto& t = controller_->telemetry();
    w.sample_head.time_s = state.time_s;
    w.sample_head.force_xyz_n = {state.O_F_ext_hat_K[0], state.O_F_ext_hat_K[1],
                                 state.O_F_ext_hat_K[2]};
    w.sample_head.force_n = t.force_n;
    w.sample_head.ee_speed_mps = t.ee_speed_mps;
    w.sample_head.speed_factor = t.speed_factor;
    w.sample_head.state = t.state;
    w.sample_head.waypoint = t.last_waypoint;
    for (int i = 0; i < n; ++i) w.tensions[i] = sim_->Snag(i).tension_n;
    samples.Push(w);  // a full queue drops the sample, never blocks
  }

  SpscQueue<WorldCommand, 256> commands;
  SpscQueue<WorldSample, 4096> samples;

 private:
  sim::SimBackend* sim_;
  const DressingController* controller_;
  const scenarios::TrialSpec* trial_;
  double period_;
  double next_sample_ = 0.0;
};

}  // namespace

TrialResult RunTrialRealtime(const scenarios::TrialSet& set, const scenarios::TrialSpec& trial_in,
                             const SharedModels& models, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  TrialResult result;
  try {
    TrialWorld world(set, trial_in, models, options);
    const scenarios::TrialSpec& trial = world.trial;
    sim::SimBackend& sim = world.sim;
    DressingController& controller = world.controller;
    dialogue::DialogueManager& chat = world.chat;
    scenarios::SimulatedParticipant& person = world.person;
    world.Begin();
    auto observer =
        std::make_unique<WorldObserver>(&sim, &controller, &trial, options.sample_period_s);
    auto& record = result.record;
    const int num_snags = std::min(sim.SnagCount(), kMaxSnags);
    int holding = -1;
    double now = 0.0;

    auto on_event = [&](const Event& e) {
      record.events.push_back(e);
      for (const auto& line : chat.OnEvent(e)) record.chat.push_back({e.time_s, "robot", line});
      person.OnEvent(e);
    };
    auto on_idle = [&] {
      WorldSample w;
      while (observer->samples.Pop(&w)) {
        now = w.time_s;
        scenarios::TimeSample s = w.sample_head;
        s.snag_tensions_n.assign(w.tensions.begin(), w.tensions.begin() + num_snags);
        record.samples.push_back(std::move(s));
        if (w.holding != holding) {
          holding = w.holding;
          person.SetHoldingSnag(w.time_s, holding);
        }
        person.OnProgress(w.time_s, w.progress);
        person.OnForce(w.time_s, w.sample_head.force_n);
      }
      for (const auto& a : person.Poll(now)) {
        switch (a.kind) {
          case scenarios::ParticipantAction::Kind::kSay: {
            record.chat.push_back({now, "participant", a.text});
            const dialogue::Turn turn = chat.OnUserText(now, a.text);
            if (!turn.reply.empty()) record.chat.push_back({now, "robot", turn.reply});
            break;
          }
          case scenarios::ParticipantAction::Kind::kFreeSnag:
            observer->commands.Push({WorldCommand::Kind::kReleaseSnag, a.snag});
            break;
          case scenarios::ParticipantAction::Kind::kPressEmergencyStop:
            observer->commands.Push({WorldCommand::Kind::kEmergencyStop, -1});
            break;
        }
      }
    };
    hw::HilOptions hil;
    hil.loop.max_duration_s = trial.time_limit_s + options.abort_grace_s;
    hil.loop.overrun_limit = options.overrun_limit;
    const hw::LoopStats stats =
        hw::RunHardwareInTheLoop(&sim, &controller, &sim.pose_source(), &world.queue, hil, on_event,
                                 on_idle, observer.get());
    on_idle();
    world.Finish(set, options, &result);
    hw::WriteLatencyJson(stats, (options.out_dir / set.name / trial.id / "latency.json").string());
  } catch (const std::exception& e) {
    result.error = e.what();
  }
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace rad::runner
