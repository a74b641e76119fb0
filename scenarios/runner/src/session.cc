#include "rad/runner/session.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "rad/common/config_error.h"

namespace rad::runner {

namespace {

using scenarios::FaultKind;
using scenarios::ParticipantAction;

scenarios::TrialSpec WithSeedOverride(const scenarios::TrialSpec& trial,
                                      const RunOptions& options) {
  scenarios::TrialSpec out = trial;
  if (options.seed_override >= 0) out.seed = static_cast<std::uint64_t>(options.seed_override);
  return out;
}

// The trial's simulated participant, fed what the world reports.
class SimulatedPerson final : public Person {
 public:
  SimulatedPerson(const scenarios::TrialSpec& trial, const std::array<double, 3>& lengths)
      : person_(trial) {
    person_.SetSegmentLengths(lengths);
  }
  void Start(double time_s) override { person_.Start(time_s); }
  void OnEvent(const Event& e) override { person_.OnEvent(e); }
  void OnWorld(const WorldReport& r) override {
    if (r.holding != holding_) {
      holding_ = r.holding;
      person_.SetHoldingSnag(r.time_s, holding_);
    }
    person_.OnProgress(r.time_s, r.progress);
    // What they feel, not the robot's estimate.
    person_.OnForce(r.time_s, FeltForce(r.person_forces_n));
    person_.OnFeel({.time_s = r.time_s,
                    .force_n = r.person_forces_n,
                    .sleeve_speed_mps = r.sliding_speed_mps,
                    .push_rad = r.person_push_rad});
  }
  std::vector<ParticipantAction> Poll(double time_s) override { return person_.Poll(time_s); }

 private:
  scenarios::SimulatedParticipant person_;
  int holding_ = -1;
};

// The robot's model behind the simulator: the one given, with the scene's reflex when enabled
// and the given model has none; none at all when neither asks for it.
std::unique_ptr<hw::LossyBackend> RobotModel(sim::SimBackend* sim, const hw::FaultPlan* robot) {
  const sim::ForceSensorConfig& f = sim->config().force_sensor;
  if (robot == nullptr && !f.reflex_enabled) return nullptr;
  hw::FaultPlan plan = robot != nullptr ? *robot : hw::FaultPlan{};
  if (f.reflex_enabled && plan.reflex_force_n <= 0.0) plan.reflex_force_n = f.reflex_threshold_n;
  return std::make_unique<hw::LossyBackend>(sim, plan);
}

}  // namespace

double FeltForce(const RegionForces& forces) { return TotalForce(forces); }

bool EnforceTimeLimit(double time_s, const scenarios::TrialSpec& trial, double abort_grace_s,
                      bool* hit, RequestQueue* requests) {
  const bool first = !*hit && time_s >= trial.time_limit_s;
  if (first) {
    *hit = true;  // out of time: end it the safe way
    requests->Push(Request::kAbort);
  }
  if (*hit && time_s >= trial.time_limit_s + abort_grace_s) requests->Push(Request::kEmergencyStop);
  return first;
}

WorldReport ReportWorld(const sim::SimBackend& sim, double time_s) noexcept {
  WorldReport r;
  r.time_s = time_s;
  r.progress = sim.PathProgress();
  r.person_forces_n = sim.PersonForces();
  r.sliding_speed_mps = sim.SkinSlidingSpeed();
  r.person_push_rad = sim.PersonPush();
  r.holding = sim.HoldingSnag();
  return r;
}

std::unique_ptr<Person> MakeSimulatedPerson(const scenarios::TrialSpec& trial,
                                            const std::array<double, 3>& segment_lengths_m) {
  return std::make_unique<SimulatedPerson>(trial, segment_lengths_m);
}

void FillControlSample(const ArmState& state, const ControllerTelemetry& t, const PersonPose& pose,
                       scenarios::TimeSample* s) noexcept {
  s->time_s = state.time_s;
  s->force_xyz_n = {state.O_F_ext_hat_K[0], state.O_F_ext_hat_K[1], state.O_F_ext_hat_K[2]};
  s->force_n = t.force_n;
  s->ee_speed_mps = t.ee_speed_mps;
  s->speed_factor = t.speed_factor;
  s->state = t.state;
  s->waypoint = t.last_waypoint;
  s->band = t.band;
  s->compliant = t.mode == ImpedanceMode::kCompliance;
  s->recovering = t.recovering;
  s->path_progress_m = t.path_progress_m;
  s->reference_speed_mps = t.reference_speed_mps;
  s->command_torque_nm = t.command_torque_nm;
  s->home_distance_m = t.home_distance_m;
  s->q = state.q;
  s->dq = state.dq;
  s->tau_j = state.tau_J;
  s->torque_xyz_nm = {state.O_F_ext_hat_K[3], state.O_F_ext_hat_K[4], state.O_F_ext_hat_K[5]};
  s->o_t_ee = state.O_T_EE;
  s->pose_valid = pose.valid;
  const Eigen::Vector3d* points[4] = {&pose.hand, &pose.wrist, &pose.elbow, &pose.shoulder};
  for (int k = 0; k < 4; ++k) {
    for (int a = 0; a < 3; ++a) s->keypoints_m[3 * k + a] = (*points[k])[a];
  }
}

std::vector<hw::InjectedFault> BackendFaults(const std::vector<scenarios::FaultSpec>& faults) {
  using Kind = hw::InjectedFault::Kind;
  std::vector<hw::InjectedFault> out;
  for (const scenarios::FaultSpec& f : faults) {
    Kind kind = Kind::kForceNan;
    switch (f.kind) {
      case FaultKind::kForceNan:
        kind = Kind::kForceNan;
        break;
      case FaultKind::kForceInf:
        kind = Kind::kForceInf;
        break;
      case FaultKind::kForceStuck:
        kind = Kind::kForceStuck;
        break;
      case FaultKind::kForceDropout:
        kind = Kind::kForceDropout;
        break;
      case FaultKind::kForceBiasStep:
        kind = Kind::kForceBiasStep;
        break;
      case FaultKind::kPoseLoss:
        kind = Kind::kPoseLoss;
        break;
      case FaultKind::kPoseJump:
        kind = Kind::kPoseJump;
        break;
      case FaultKind::kEmergencyStop:
        kind = Kind::kEmergencyStop;
        break;
      case FaultKind::kChatSilence:
        continue;  // the person's side: the session swallows the text
    }
    out.push_back({kind, f.at_s, f.duration_s, f.value});
  }
  return out;
}

Session::Session(const scenarios::TrialSet& set, const scenarios::TrialSpec& trial,
                 const SharedModels& models, const RunOptions& options,
                 std::unique_ptr<Person> person, SessionHooks* hooks, const hw::FaultPlan* robot)
    : trial_(WithSeedOverride(trial, options)),
      options_(options),
      sim_(BuildSimConfig(set, trial_, options.models_dir)),
      robot_(RobotModel(&sim_, robot)),
      faults_(robot_ ? static_cast<ArmBackend*>(robot_.get()) : &sim_, &sim_.pose_source(),
              BackendFaults(trial_.faults), [this] { sim_.PressEmergencyStop(); }),
      controller_(trial_.controller, models.kinematics),
      properties_(models.properties),
      monitor_(std::make_unique<verification::Monitor>(
          models.properties,
          verification::ConfigConstants(trial_.controller, sim_.ControlPeriod()))),
      chat_(models.classifier, models.dialogue.domain, &queue_),
      person_(std::move(person)),
      hooks_(hooks),
      reports_(std::make_unique<SpscQueue<WorldReport, 4096>>()),
      samples_(std::make_unique<SpscQueue<WorldSample, 4096>>()),
      commands_(std::make_unique<SpscQueue<WorldCommand, 256>>()) {
  controller_.AttachMonitor(monitor_.get());
  sim_.Configure();
  sim_.Start();
  num_snags_ = sim_.SnagCount();
  if (num_snags_ > kMaxSnags) {
    throw ConfigError(set.source_file, 0, 0,
                      "trial '" + trial_.id + "' schedules " + std::to_string(num_snags_) +
                          " snags; a session takes at most " + std::to_string(kMaxSnags));
  }
  if (!person_) person_ = std::make_unique<SimulatedPerson>(trial_, SegmentLengths(sim_.config()));
  for (const auto& [situation, alternatives] : trial_.phrases) {
    for (const std::string& a : alternatives) {
      if (scenarios::IsAudioPhrase(a) && !options_.listen) {
        throw ConfigError(set.source_file, 0, 0,
                          "trial '" + trial_.id + "', phrase '" + situation +
                              "' is a recording, and this run has no speech recognition (a build "
                              "with PocketSphinx transcribes it)");
      }
    }
  }
}

Session::~Session() = default;

ArmState Session::Begin() {
  sim_.Read(&state_);
  controller_.Reset(state_);
  person_->Start(state_.time_s);
  return state_;
}

bool Session::Step() {
  faults_.Read(&state_);
  pose_ = faults_.pose_source().Latest(state_.time_s);
  const ArmCommand command = controller_.Tick(state_, pose_, &queue_);
  for (const Event& e : controller_.events()) Deliver(e);
  controller_.ClearEvents();
  Report(state_);
  Converse(state_.time_s);
  ApplyAndSample(state_);
  if (hooks_ != nullptr) hooks_->BeforeWrite(state_.time_s);
  if (command.motion_finished) {
    if (controller_.state() == ControllerState::kEmergencyStopped) BrakeTail();
    return false;
  }
  if (faults_.Write(command) == BackendStatus::kFault) {
    throw std::runtime_error("simulator fault at t = " + std::to_string(state_.time_s) +
                             " s: " + faults_.LastError());
  }
  return true;
}

// After an emergency stop the trial's log goes on while the brakes bring the arm to rest (the
// robot writes nothing: the plant brakes), so that it shows where and how the arm stopped.
void Session::BrakeTail() {
  constexpr double kMaxTailS = 1.0;     // the brakes stop the arm well within this [s]
  constexpr double kAtRestMps = 0.005;  // TCP speed below which the arm counts as stopped [m/s]
  constexpr double kQuietS = 0.05;      // ...for this long [s]
  const int max_ticks = static_cast<int>(kMaxTailS / sim_.ControlPeriod());
  double quiet_since_s = state_.time_s;
  for (int k = 0; k < max_ticks && state_.time_s - quiet_since_s < kQuietS; ++k) {
    const double before_s = state_.time_s;
    if (faults_.Write(ArmCommand{}) == BackendStatus::kFault) return;
    faults_.Read(&state_);
    if (state_.time_s <= before_s) return;  // a backend that no longer steps (a reflex): done
    // The controller stays stopped; its tick keeps the telemetry (speed, force) current.
    controller_.Tick(state_, faults_.pose_source().Latest(state_.time_s), nullptr);
    for (const Event& e : controller_.events()) Deliver(e);
    controller_.ClearEvents();
    Report(state_);
    ApplyAndSample(state_);
    if (controller_.telemetry().ee_speed_mps >= kAtRestMps) quiet_since_s = state_.time_s;
  }
}

void Session::BeforeWrite(const ArmState& state, const ArmCommand& /*command*/) noexcept {
  Report(state);
  ApplyAndSample(state);
}

void Session::Report(const ArmState& state) noexcept {
  WorldReport r = ReportWorld(sim_, state.time_s);
  r.force_n = controller_.telemetry().force_n;
  reports_->Push(r);  // a full queue drops the report, never blocks
}

void Session::ApplyAndSample(const ArmState& state) noexcept {
  WorldCommand c;
  while (commands_->Pop(&c)) {
    if (c.kind == WorldCommand::Kind::kEmergencyStop) {
      sim_.PressEmergencyStop();
    } else if (c.kind == WorldCommand::Kind::kMovePerson) {
      if (c.region >= 0 && c.region < kBodyRegionCount) {
        sim_.MovePersonTowardNeutral(kBodyRegions[c.region].region, c.fraction, c.duration_s);
      }
    } else if (c.snag >= 0 && c.snag < num_snags_) {
      sim_.ReleaseSnag(c.snag);
    }
  }
  controller_.SetPersonForces(sim_.PersonForces());  // what the monitors see at the next tick
  WorldSample w;
  const ControllerTelemetry& t = controller_.telemetry();
  FillControlSample(state, t, pose_, &w.head);
  for (int i = 0; i < num_snags_; ++i) w.tensions[i] = sim_.Snag(i).tension_n;
  w.head.person_force_n = sim_.PersonForces();
  w.head.caught_region = sim_.CaughtRegion();
  w.head.skin_sliding_mps = sim_.SkinSlidingSpeed();
  // A row every sample period, and at every tick with an event and the tick before it, so the
  // log has the signals exactly where the events happened (the offline check reads them there).
  const bool due = state.time_s + 1e-9 >= next_sample_s_;
  const bool event_tick = t.events > 0;
  if (due) next_sample_s_ += options_.sample_period_s;
  if (event_tick && previous_valid_ && !previous_logged_) samples_->Push(previous_);
  if (due || event_tick) samples_->Push(w);  // a full queue drops the sample, never blocks
  previous_ = w;
  previous_valid_ = true;
  previous_logged_ = due || event_tick;
}

void Session::RobotSays(double time_s, const std::vector<std::string>& lines) {
  for (const std::string& line : lines) {
    record_.chat.push_back({time_s, "robot", line});
    if (hooks_ != nullptr) hooks_->OnChat(record_.chat.back());
  }
}

void Session::Deliver(const Event& e) {
  record_.events.push_back(e);
  if (hooks_ != nullptr) hooks_->OnEvent(e);
  RobotSays(e.time_s, chat_.OnEvent(e));
  person_->OnEvent(e);
  if (hooks_ != nullptr) hooks_->AfterEvent(e);
}

const scenarios::FaultSpec* Session::Silence(double time_s) const {
  for (const scenarios::FaultSpec& f : trial_.faults) {
    if (f.kind == FaultKind::kChatSilence && f.ActiveAt(time_s)) return &f;
  }
  return nullptr;
}

bool Session::Say(double time_s, const std::string& text, const std::string& felt,
                  const dialogue::Heard* heard) {
  if (const scenarios::FaultSpec* silence = Silence(time_s); silence != nullptr) {
    // The reply never comes; only a listener (the console) learns why.
    if (hooks_ != nullptr) {
      hooks_->OnUnheard(time_s, text,
                        silence->duration_s <= 0.0 ? -1.0 : silence->at_s + silence->duration_s);
    }
    return false;
  }
  record_.chat.push_back({time_s, "participant", text, felt});
  if (hooks_ != nullptr) hooks_->OnChat(record_.chat.back());
  const dialogue::Turn turn =
      heard != nullptr ? chat_.OnUserSpeech(time_s, text, *heard) : chat_.OnUserText(time_s, text);
  if (hooks_ != nullptr) hooks_->OnTurn(turn);
  if (!turn.reply.empty()) RobotSays(time_s, {turn.reply});
  return true;
}

void Session::Drain() {
  WorldReport r;
  while (reports_->Pop(&r)) {
    now_s_ = r.time_s;
    person_->OnWorld(r);
  }
  WorldSample w;
  while (samples_->Pop(&w)) {
    scenarios::TimeSample s = w.head;
    s.snag_tensions_n.assign(w.tensions.begin(), w.tensions.begin() + num_snags_);
    record_.samples.push_back(std::move(s));
  }
}

void Session::Converse(double time_s) {
  Drain();
  const double t = time_s >= 0.0 ? time_s : now_s_;
  for (const ParticipantAction& a : person_->Poll(t)) {
    switch (a.kind) {
      case ParticipantAction::Kind::kSay:
        if (scenarios::IsAudioPhrase(a.text)) {
          // Spoken: what the recognizer heard goes to the chatbot; silence says nothing.
          dialogue::Heard heard;
          const std::string text =
              options_.listen(scenarios::AudioPhrasePath(a.text, trial_.source_file), &heard);
          if (!text.empty()) Say(t, text, a.cause, &heard);
        } else {
          Say(t, a.text, a.cause);
        }
        break;
      case ParticipantAction::Kind::kFreeSnag:
        commands_->Push({WorldCommand::Kind::kReleaseSnag, a.snag});
        break;
      case ParticipantAction::Kind::kPressEmergencyStop:
        commands_->Push({WorldCommand::Kind::kEmergencyStop, -1});
        break;
      case ParticipantAction::Kind::kMoveArm:
        commands_->Push({WorldCommand::Kind::kMovePerson, -1, a.region, a.fraction, a.duration_s});
        break;
    }
  }
  if (EnforceTimeLimit(t, trial_, options_.abort_grace_s, &limit_hit_, &queue_) &&
      hooks_ != nullptr) {
    hooks_->OnTimeLimit(t);
  }
}

void Session::End() {
  Drain();
  faults_.Stop();
}

void Session::WriteOutputs(const scenarios::TrialSet& set, TrialResult* result) {
  result->mujoco_warnings = sim_.WarningCount();
  result->record = record_;
  result->summary = scenarios::WriteTrialOutputs(options_.out_dir, set, trial_, record_,
                                                 &properties_, true, &result->verdict);
  scenarios::WriteFileAtomic(options_.out_dir / set.name / trial_.id / "dialogue.jsonl",
                             FormatDialogueJsonl(chat_.log()));
  if (options_.extra_output)
    options_.extra_output(options_.out_dir / set.name / trial_.id, record_);
}

}  // namespace rad::runner
