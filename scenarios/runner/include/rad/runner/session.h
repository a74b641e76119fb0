// One trial advanced one control period at a time, with no clock of its own: the simulated world
// behind the robot's model and the trial's faults, the controller, the chatbot, the person and
// the recorder. The callers only decide how time passes and where the person's text comes from:
// the batch replay calls Step as fast as it can, `rad chat` paces Step by the wall clock with a
// person at the console, and `rad run --realtime` gives the control side to hw::RealtimeLoop's
// thread (the session is its TickObserver) and calls the conversation side from its own.
//
// A period on the control side (allocation-free): read the backend through the faults, tick,
// report the world (path progress, the force read, the snag holding the fabric), apply what the
// person did to the world, sample, write. On the conversation side: the events go to the
// recorder, the chatbot and the person; the reports to the person; the person's actions to the
// chatbot or, through a queue, to the world. Step runs the two sides one after the other.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "rad/controller/dressing_controller.h"
#include "rad/dialogue/dialogue_manager.h"
#include "rad/hw/fault_backend.h"
#include "rad/hw/lossy_backend.h"
#include "rad/hw/realtime_loop.h"
#include "rad/runner/trial_runner.h"
#include "rad/scenarios/participant.h"
#include "rad/scenarios/writers.h"
#include "rad/sim/sim_backend.h"
#include "rad/verification/monitor.h"

namespace rad::runner {

inline constexpr int kMaxSnags = 32;  // snags a session samples and reports [count]

// What the control side tells the person each period.
struct WorldReport {
  double time_s = 0.0;    // [s]
  double progress = 0.0;  // share of the dressing path covered (SimBackend::PathProgress)
  double force_n = 0.0;   // the force the controller read [N]
  // What the person feels: the force on their arm per body region (SimBackend::PersonForces,
  // kBodyRegions' order) [N]
  RegionForces person_forces_n{};
  double sliding_speed_mps = 0.0;  // SimBackend::SkinSlidingSpeed [m/s]
  double person_push_rad = 0.0;    // SimBackend::PersonPush [rad]
  int holding = -1;                // the snag holding the fabric, -1 none (SimBackend::HoldingSnag)
};

// What the person feels of the forces per region: the load on the whole arm, their sum [N].
[[nodiscard]] double FeltForce(const RegionForces& forces);

// The world's side of a report from the simulator at `time_s` (force_n left 0: the controller's).
[[nodiscard]] WorldReport ReportWorld(const sim::SimBackend& sim, double time_s) noexcept;

// The person's side of a session: the simulated participant, or someone at a console.
class Person {
 public:
  virtual ~Person() = default;
  virtual void Start(double /*time_s*/) {}
  virtual void OnEvent(const Event& /*e*/) {}
  virtual void OnWorld(const WorldReport& /*report*/) {}
  // Removes and returns every action due at or before `time_s`, in time order.
  virtual std::vector<scenarios::ParticipantAction> Poll(double time_s) = 0;
};

// What a driver adds to a session (stills, video, console output). Every hook runs on the
// conversation side.
// A trial's time limit at `time_s`: the first time it is reached, a safe abort is asked for and
// true returned (`*hit` set); from abort_grace_s after it, the emergency stop, every call.
bool EnforceTimeLimit(double time_s, const scenarios::TrialSpec& trial, double abort_grace_s,
                      bool* hit, RequestQueue* requests);

// The trial's simulated participant (scenarios::SimulatedParticipant) fed what the world reports;
// `segment_lengths_m` as SegmentLengths gives them.
std::unique_ptr<Person> MakeSimulatedPerson(const scenarios::TrialSpec& trial,
                                            const std::array<double, 3>& segment_lengths_m);

// The controller's side of a time-series row: the robot's state, the controller's telemetry and
// the person's pose it was given (the world's fields are the caller's).
void FillControlSample(const ArmState& state, const ControllerTelemetry& telemetry,
                       const PersonPose& pose, scenarios::TimeSample* sample) noexcept;

class SessionHooks {
 public:
  virtual ~SessionHooks() = default;
  // Each event, after the recorder and before the chatbot's lines about it.
  virtual void OnEvent(const Event& /*e*/) {}
  // Each event, after the chatbot and the person had it.
  virtual void AfterEvent(const Event& /*e*/) {}
  // Each line of the conversation, as recorded.
  virtual void OnChat(const scenarios::ChatLine& /*line*/) {}
  // Each text the chatbot understood (its intent, confidence and request).
  virtual void OnTurn(const dialogue::Turn& /*turn*/) {}
  // Step only: after the period's world actions and sample, before its command is written.
  virtual void BeforeWrite(double /*time_s*/) {}
  // The time limit was reached: the session asks for a safe abort.
  virtual void OnTimeLimit(double /*time_s*/) {}
  // The person said `text` while a chat_silence fault cut the link: the chatbot never had it.
  // `silent_until_s` is when the silence ends, negative when it lasts to the end of the trial.
  virtual void OnUnheard(double /*time_s*/, const std::string& /*text*/,
                         double /*silent_until_s*/) {}
};

class Session final : public hw::TickObserver {
 public:
  // `person` null: the trial's simulated participant. `hooks` may be null and must outlive the
  // session. `robot` is the real robot's model the simulator runs behind (lost packets, the
  // collision reflex); without one, a reflex enabled in the scene's `force_sensor` gets one.
  // @throws ConfigError or BackendError when the trial's world cannot be built.
  Session(const scenarios::TrialSet& set, const scenarios::TrialSpec& trial,
          const SharedModels& models, const RunOptions& options,
          std::unique_ptr<Person> person = nullptr, SessionHooks* hooks = nullptr,
          const hw::FaultPlan* robot = nullptr);
  ~Session() override;
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // @pre before Begin.
  void set_hooks(SessionHooks* hooks) { hooks_ = hooks; }
  // Resets the controller on the first reading and starts the person's clock there.
  ArmState Begin();
  // One control period, both sides; false once the controller has finished its motion (nothing
  // is written then; after an emergency stop the braking is stepped and logged first, up to
  // 1 s, until the arm is still). @throws std::runtime_error when the backend faults.
  bool Step();
  // The conversation side: events, reports, samples, the person's actions, the time limit.
  // `time_s` < 0: the time of the newest report.
  void Deliver(const Event& e);
  void Converse(double time_s = -1.0);
  // Takes the last reports and samples in and stops the backend.
  void End();
  // Writes the trial's logs, summary and dialogue.jsonl under out_dir/SET/TRIAL/, filling
  // `result` (called after End).
  void WriteOutputs(const scenarios::TrialSet& set, TrialResult* result);

  // The control side's hooks, for hw::RealtimeLoop's thread (allocation-free).
  void BeforeWrite(const ArmState& state, const ArmCommand& command) noexcept override;

  // What the control side ticks against: the simulator behind the robot's model and the faults.
  [[nodiscard]] ArmBackend& backend() { return faults_; }
  [[nodiscard]] PoseSource& pose() { return faults_.pose_source(); }
  [[nodiscard]] sim::SimBackend& sim() { return sim_; }
  [[nodiscard]] const sim::SimBackend& sim() const { return sim_; }
  [[nodiscard]] DressingController& controller() { return controller_; }
  [[nodiscard]] const DressingController& controller() const { return controller_; }
  [[nodiscard]] RequestQueue& requests() { return queue_; }
  [[nodiscard]] dialogue::DialogueManager& chat() { return chat_; }
  [[nodiscard]] const scenarios::TrialSpec& trial() const { return trial_; }
  [[nodiscard]] scenarios::TrialRecord& record() { return record_; }
  [[nodiscard]] const ArmState& state() const { return state_; }
  // The person says something now (recorded, understood, answered); false when a chat-silence
  // fault swallows it. `felt`: what made them say it, for the log (ChatLine::felt); `heard`: a
  // spoken message's recording and transcript (dialogue.jsonl keeps them), null when typed.
  bool Say(double time_s, const std::string& text, const std::string& felt = {},
           const dialogue::Heard* heard = nullptr);

 private:
  struct WorldCommand {
    enum class Kind : std::uint8_t {
      kReleaseSnag,
      kEmergencyStop,
      kMovePerson
    } kind = Kind::kReleaseSnag;
    int snag = -1;          // kReleaseSnag
    int region = -1;        // kMovePerson: the body region holding the fabric (kBodyRegions)
    double fraction = 0;    // kMovePerson: of the way toward the neutral posture [0, 1]
    double duration_s = 0;  // kMovePerson [s]
  };
  struct WorldSample {
    scenarios::TimeSample head;  // without the tensions
    std::array<double, kMaxSnags> tensions{};
  };

  // Control side, allocation-free.
  void BrakeTail();
  void Report(const ArmState& state) noexcept;
  void ApplyAndSample(const ArmState& state) noexcept;
  // Conversation side.
  void Drain();
  void RobotSays(double time_s, const std::vector<std::string>& lines);
  // The chat_silence fault active at `time_s`, nullptr when the link carries text.
  [[nodiscard]] const scenarios::FaultSpec* Silence(double time_s) const;

  scenarios::TrialSpec trial_;
  RunOptions options_;
  sim::SimBackend sim_;
  std::unique_ptr<hw::LossyBackend> robot_;  // null: the simulator is the robot
  hw::FaultInjectingBackend faults_;
  DressingController controller_;
  const verification::PropertySet& properties_;
  std::unique_ptr<verification::Monitor> monitor_;  // in the controller's tick
  RequestQueue queue_;
  dialogue::DialogueManager chat_;
  std::unique_ptr<Person> person_;
  SessionHooks* hooks_;
  scenarios::TrialRecord record_;
  int num_snags_ = 0;

  // Control side.
  ArmState state_{};
  PersonPose pose_{};  // the pose the controller was last given
  double next_sample_s_ = 0.0;
  // The last tick's sample, logged too when the next tick has an event and it was not, so the
  // log shows every event's tick and the tick before it (prev() in a property reads that).
  WorldSample previous_;
  bool previous_valid_ = false;
  bool previous_logged_ = false;
  // Between the sides.
  std::unique_ptr<SpscQueue<WorldReport, 4096>> reports_;
  std::unique_ptr<SpscQueue<WorldSample, 4096>> samples_;
  std::unique_ptr<SpscQueue<WorldCommand, 256>> commands_;
  // Conversation side.
  double now_s_ = 0.0;  // time of the newest report [s]
  bool limit_hit_ = false;
};

// The trial's faults as the backend decorator takes them (chat silence stays with the session).
std::vector<hw::InjectedFault> BackendFaults(const std::vector<scenarios::FaultSpec>& faults);

}  // namespace rad::runner
