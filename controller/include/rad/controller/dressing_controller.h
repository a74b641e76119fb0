// The dressing controller: pulls the sleeve from the hand over the wrist (LWRS), elbow (LELB) and
// shoulder (LSHO) and runs the garment-snag and pain strategies. One `Tick` per control period:
// state + person pose + queued requests in, torque command + events out. The tick allocates
// nothing, locks nothing, does no I/O and reads no clock: time comes in through ArmState.
//
// Parts: the requests dispatch through kRequestTable (request_table.h), the snag strategy is a
// SnagStrategy from the registry (snag_strategy.h), the hazard detectors (hazards.h) run as a
// list each tick, the keypoints go through a PoseFilter and the snag episodes through a
// SnagTracker; every part emits through one EventSink.
//
// Strategies (see controller/README.md for the full transition table):
//  - force bands: a rise above potential_snag_n starts a snag, above hazardous_n escalates it;
//  - human: stop, hold stiff for hold_before_compliance_s, yield (compliance) and ask; on
//    "assist" stay compliant until "fixed", then resume; "cannot resolve" asks abort-or-autonomous;
//  - autonomous: stop, hold, yield for recovery_compliance_s, retract retract_distance_m along the
//    path on a path raised adjust_step_m per attempt, re-approach; resolved when the force is back
//    in the normal band; recovery_timeout_s after the escalation it aborts;
//  - hybrid: autonomous attempts first (hybrid_max_attempts), then ask the person;
//  - pain: pause and ask; "more gentle" lowers the speed factor by speed_step and asks again; a
//    request below min_speed_factor aborts;
//  - baseline (strategy none, pain disabled): the path goes on whatever the force; only the
//    emergency stop halts it.
// Abort: open the gripper, move to the safe pose, then home. Every run ends in kCompleted,
// kAborted or kEmergencyStopped, at rest.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <memory>

#include "rad/controller/arm_types.h"
#include "rad/controller/controller_config.h"
#include "rad/controller/event_sink.h"
#include "rad/controller/events.h"
#include "rad/controller/force_monitor.h"
#include "rad/controller/hazard.h"
#include "rad/controller/hazards.h"
#include "rad/controller/impedance_controller.h"
#include "rad/controller/kinematics.h"
#include "rad/controller/person_pose.h"
#include "rad/controller/point_motion.h"
#include "rad/controller/pose_filter.h"
#include "rad/controller/request_table.h"
#include "rad/controller/snag_strategy.h"
#include "rad/controller/snag_tracker.h"
#include "rad/controller/waypoints.h"
#include "rad/verification/monitor.h"

namespace rad {

// What the controller is doing, for logs, plots and the HUD. Updated every tick.
struct ControllerTelemetry {
  double time_s = 0.0;  // [s]
  ControllerState state = ControllerState::kIdle;
  ForceBand band = ForceBand::kNormal;
  double force_n = 0.0;              // filtered end-effector force magnitude [N]
  double speed_factor = 1.0;         // live speed factor [fraction of dressing speed]
  double ee_speed_mps = 0.0;         // measured end-effector speed [m/s]
  double reference_speed_mps = 0.0;  // speed of the motion reference [m/s]
  int target_waypoint = -1;          // waypoint being approached, -1 none
  int last_waypoint = -1;            // last waypoint reached, -1 none
  int snag_count = 0;                // snags started so far
  int attempt = 0;                   // autonomous attempts in the current snag
  ImpedanceMode mode = ImpedanceMode::kTrajectory;
  Eigen::Vector3d ee_position = Eigen::Vector3d::Zero();         // [m]
  Eigen::Vector3d reference_position = Eigen::Vector3d::Zero();  // [m]
  double path_progress_m = 0.0;    // distance the reference advanced in path states [m]
  double home_distance_m = 0.0;    // the reference (commanded point) to home [m]
  double command_torque_nm = 0.0;  // norm of the commanded joint torques [Nm]
  bool recovering = false;         // autonomous recovery is running (its clock runs)
  int events = 0;                  // events emitted in this tick
};

// Faults planted in the controller on purpose, for proving that the safety properties catch
// them (tests/verification). Never set by a configuration file or the command line.
enum class Mutation : std::uint8_t {
  kNone = 0,
  kPauseOneTickLate,     // the hazardous force stops the path one tick after it is seen
  kAdvanceDuringHazard,  // the path goes on through a hazardous force
  kRaiseSpeedAfterPain,  // "more gentle" raises the speed by the step instead of lowering it
  kSkipHomeOnAbort,      // the abort ends at the safe pose, never going home
};

class DressingController final : private HazardResponse {
 public:
  // @pre `kinematics` outlives the controller. @throws ConfigError for an invalid config (an
  // unknown `snag.strategy` included).
  DressingController(const ControllerConfig& config, const PandaKinematics& kinematics);
  DressingController(const DressingController&) = delete;
  DressingController& operator=(const DressingController&) = delete;
  ~DressingController() = default;

  // Starts over in kIdle, holding the measured pose of `state`.
  void Reset(const ArmState& state);

  // One control period. Pops every queued request, appends events to `events()` (not cleared
  // here: the caller drains them), returns the command. Allocation-free.
  ArmCommand Tick(const ArmState& state, const PersonPose& pose, RequestQueue* requests);

  // Runs `hazard` every tick after the built-in detectors. Call before the first Tick.
  // @pre `hazard` outlives the controller. @throws std::length_error beyond kMaxHazards.
  void AddHazard(Hazard* hazard);
  static constexpr std::size_t kMaxHazards = 8;

  // Runs `monitor` at the end of every tick on the tick's frame (verification/signals.h): a
  // property that turns false emits ev::PropertyViolated, and one marked `stop` starts the abort
  // (AbortReason::kPropertyViolated). Allocation-free per tick. @pre `monitor` outlives the
  // controller (or is detached with null); Reset resets it.
  void AttachMonitor(verification::Monitor* monitor);
  // The force on the person per body region [N] for the monitors, where the backend measures it
  // (the simulator); NaN (unknown) otherwise.
  void SetPersonForces(const RegionForces& force_n) { person_force_n_ = force_n; }
  // Plants a fault for the verification tests (Mutation); kNone is the real controller.
  void SetMutationForTesting(Mutation mutation) { mutation_ = mutation; }

  [[nodiscard]] const EventBuffer& events() const { return events_; }
  void ClearEvents() { events_.Clear(); }
  [[nodiscard]] const ControllerTelemetry& telemetry() const { return telemetry_; }
  [[nodiscard]] ControllerState state() const { return state_; }
  [[nodiscard]] const ControllerConfig& config() const { return config_; }
  // Where the path goes now, from the filtered keypoints [m] (for plots and the dry run).
  [[nodiscard]] Eigen::Vector3d WaypointPosition(int waypoint) const;

 private:
  // Where an exit (finish or abort) sequence is.
  enum class ExitPhase : std::uint8_t { kOpening, kSafe, kHome, kSettling };

  // HazardResponse: what a detector may ask.
  void StopForSnag() override { StartSnagResponse(); }
  void Abort(AbortReason reason) override { StartAbort(reason); }
  void HoldForPerson() override;
  void AskGentlerOrAbort() override;
  void SlowDown(double speed_factor) override;

  void HandleRequest(Request r, const HazardInput& in);
  void Act(RequestAction action, Request r, const HazardInput& in);
  void StepState();
  void StepExit();
  void EnterState(ControllerState next);
  template <class Payload>
  void Emit(const Payload& payload) {
    sink_.Emit(payload);
  }
  void Prompt(PromptKind kind);
  void SetCompliance(bool on);
  void HoldHere();
  void StartSnagResponse();
  void StartRobotRecovery();
  void StartAutonomousCycle();
  void ResolveEscalatedSnag();
  void ResumeDressing();
  void StartAbort(AbortReason reason);
  void CheckRecoveryTimeout();
  bool HazardBlocksPath();
  void StartHumanPrompt();
  void StartFinish();
  void PauseForUser();
  bool MoveTo(const Eigen::Vector3d& target, double speed);
  [[nodiscard]] bool IsMoving() const;
  [[nodiscard]] bool AtRest() const;
  [[nodiscard]] double TimeInState() const { return now_ - state_since_; }
  [[nodiscard]] Eigen::Vector3d PathDirection() const;
  // The path state that heads for target_waypoint_: aligning on the first way to the hand.
  [[nodiscard]] ControllerState PathState() const;
  // Whether a mutation keeps the path going at a hazard this tick.
  [[nodiscard]] bool MutantIgnoresHazard() const;
  void UpdateTelemetry(const ArmCommand& command);
  void RunMonitor(std::size_t first_event);

  ControllerConfig config_;
  const PandaKinematics& kinematics_;
  double now_ = 0.0;  // the tick's time [s]; events are stamped with it
  ForceMonitor force_;
  EventBuffer events_;
  EventSink sink_;
  CartesianImpedanceController impedance_;
  PointMotion motion_;
  PoseFilter pose_;
  SnagTracker snags_;
  std::unique_ptr<SnagStrategy> strategy_;
  bool stops_for_hazards_;  // false for the baseline: hazards are logged only
  PoseLossHazard pose_loss_;
  ForceSensorHazard force_sensor_;
  ForceBandHazard force_bands_;
  PainReportHazard pain_reports_;
  // Run in this order every tick: pose loss, the force sensor, the force bands, pain reports.
  std::array<Hazard*, kMaxHazards> hazards_{};
  std::size_t num_hazards_ = 0;
  ControllerTelemetry telemetry_;

  ControllerState state_ = ControllerState::kIdle;
  ControllerState paused_from_ = ControllerState::kIdle;  // state to resume after a user pause
  double last_time_ = -1.0;
  double dt_ = 1e-3;
  double state_since_ = 0.0;
  double speed_factor_ = 1.0;
  int target_waypoint_ = kHandAlign;
  int last_waypoint_ = -1;
  int pass_ = 1;            // dressing pass under way (MotionConfig::passes) [count]
  bool returning_ = false;  // on the way back down to the hand between passes
  AbortReason abort_reason_ = AbortReason::kNone;
  ExitPhase exit_phase_ = ExitPhase::kOpening;
  bool exit_is_abort_ = false;
  bool compliant_ = false;
  GripperAction gripper_ = GripperAction::kNone;
  GripperAction gripper_sent_ = GripperAction::kNone;
  bool gripper_grasped_ = false;  // as the backend last reported

  // Measured and reference poses.
  Vector7d q_ = Vector7d::Zero();
  Vector7d dq_ = Vector7d::Zero();
  Eigen::Isometry3d tip_ = Eigen::Isometry3d::Identity();
  Matrix67d jacobian_ = Matrix67d::Zero();
  CartesianTarget target_;
  Eigen::Quaterniond dressing_orientation_ = Eigen::Quaterniond::Identity();
  Vector7d q_home_ = Vector7d::Zero();
  Eigen::Vector3d home_position_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d safe_position_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d hold_point_ = Eigen::Vector3d::Zero();  // where the escalation stopped us
  Eigen::Vector3d retract_point_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d path_offset_ = Eigen::Vector3d::Zero();  // autonomous adjustment [m]
  bool autonomous_active_ = false;                         // the recovery clock runs
  double recovery_clock_s_ = 0.0;                          // when autonomous recovery began [s]

  // Verification.
  verification::Monitor* monitor_ = nullptr;
  verification::Frame frame_;
  RegionForces person_force_n_;
  double path_progress_m_ = 0.0;  // [m]
  Mutation mutation_ = Mutation::kNone;
  bool hazardous_last_tick_ = false;
};

}  // namespace rad
