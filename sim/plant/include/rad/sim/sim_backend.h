// The simulated Panda in the dressing scene, behind the same ArmBackend seam as the real arm.
//
// Each Write applies the command for one control period (1 ms): the torques go to the motor
// actuators (clamped to +-87 / +-12 N m like the real limits), the arm's gravity torques are
// added as the real robot adds them in torque control, and physics advances by
// control_period / timestep steps. Read then reports what libfranka would: q, dq, tau_J,
// O_T_EE (TCP), coriolis, and O_F_ext_hat_K estimated from the joint-torque residual of the
// constraint forces (weld to the sleeve, hand contacts) through the sensor model.
//
// Not thread-safe; one instance per trial. Everything inside Write/Read is allocation-free.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "rad/common/body_regions.h"
#include "rad/controller/arm_backend.h"
#include "rad/sim/person_forces.h"
#include "rad/sim/pose_sensor.h"
#include "rad/sim/rng.h"
#include "rad/sim/scene_builder.h"
#include "rad/sim/sim_config.h"
#include "rad/sim/wrench_sensor.h"

namespace rad::sim {

// What a snag is doing, for logs and tests.
struct SnagStatus {
  bool active = false;  // triggered and not yet released
  bool released = false;
  double release_travel_m = 0.0;  // ForwardTravel() when it was released [m]
  double trigger_time_s = -1.0;
  double release_time_s = -1.0;
  double tension_n = 0.0;  // current spring tension, or direct-force magnitude [N]
  double peak_tension_n = 0.0;
};

class SimBackend final : public ArmBackend {
 public:
  // `config.models_dir` must name the models folder. Nothing is loaded before Configure.
  explicit SimBackend(SimConfig config);
  ~SimBackend() override;

  // Builds and loads the scene, places robot and sleeve, lets the sleeve settle with the arm
  // braked. @throws BackendError (wrapping ConfigError messages).
  void Configure() override;
  // Releases the brakes (or recovers from a released user stop); time restarts at 0. The robot's
  // collision reflex is not modelled here: hw::LossyBackend is the robot's model in front of it.
  // @throws BackendError when not configured or while the user stop is pressed.
  void Start() override;
  BackendStatus Read(ArmState* state) override;
  BackendStatus Write(const ArmCommand& command) override;
  void Stop() noexcept override;
  [[nodiscard]] double ControlPeriod() const override { return config_.physics.control_period_s; }
  [[nodiscard]] std::string LastError() const override { return last_error_; }

  // Emergency (user) stop: the joints are braked, robot_mode = kUserStopped, Read and Write
  // return kStopped until it is released and Start is called again.
  void PressEmergencyStop();
  void ReleaseEmergencyStop();

  // Snags (indices into config().snags).
  [[nodiscard]] int SnagCount() const { return static_cast<int>(snags_.size()); }
  [[nodiscard]] const SnagStatus& Snag(int id) const { return snags_.at(id).status; }
  void TriggerSnag(int id);  // starts it now, whatever its trigger
  void ReleaseSnag(int id);  // frees it now (the person or the scenario did it)
  // The snag holding the fabric after the last Write, -1 none: the tightest active snag that
  // cannot slip free by itself (breakaway_n 0), else the tightest light one. A light snag whose
  // tension reaches its breakaway_n is released in that same Write (after being counted here).
  [[nodiscard]] int HoldingSnag() const { return holding_snag_; }
  // While true, the person works on fabric_caught snags released by person_help; each is freed
  // after its fixing_time_s of help.
  void SetPersonHelping(bool helping) { helping_ = helping; }

  // The person frees fabric caught on `region` by straightening: over `duration_s` from now the
  // joints that move that part (hand: wrist flexion and pronation; forearm: those and the elbow;
  // elbow: the elbow; upper arm: the elbow and the shoulder's rotation; shoulder/torso: the
  // shoulder's three) go `fraction` [0, 1] of the way from the posture toward the library's
  // `neutral` one, so never past the person's relaxed range; a neutral arm does not move. Whether
  // that frees the fabric is the physics'. The move stays (the person holds the new angles). At
  // most kMaxPersonMoves per trial, later ones ignored; allocation-free.
  // For the hand, a thumb pointing out (`person.thumb_along_palm: false`) is also tucked in
  // along the palm over the same time, all the way (any fraction > 0).
  static constexpr int kMaxPersonMoves = 16;
  void MovePersonTowardNeutral(BodyRegion region, double fraction, double duration_s);
  // How far the thumb has been tucked in [0 pointing out, 1 along the palm]; 0 without a thumb
  // that can move.
  [[nodiscard]] double ThumbTuck() const;
  // Angle each person joint has been moved by MovePersonTowardNeutral so far, in kPersonJoints'
  // order, at the end of each move's ramp [rad].
  [[nodiscard]] std::array<double, 6> PersonMoves() const;

  // The simulated camera (fed every tick).
  [[nodiscard]] SimPoseSource& pose_source() { return pose_; }
  // Ground truth, for logs and tests.
  [[nodiscard]] Keypoints TrueKeypoints() const;
  [[nodiscard]] const Wrench& TrueExternalWrench() const { return true_wrench_; }
  // The external joint torques behind it: constraint forces on the arm plus the pull of snags
  // anchored on a robot link [N m].
  [[nodiscard]] const JointVector& TrueExternalTorque() const { return tau_ext_; }
  // The force on the person per body region after the last Write: contacts with the sleeve and
  // the robot, and the pull of snags caught on the limb. Magnitudes [N]; the meter has the
  // vectors (base frame, acting on the person).
  [[nodiscard]] const RegionForces& PersonForces() const { return person_forces_.magnitudes(); }
  [[nodiscard]] const PersonForceMeter& person_force_meter() const { return person_forces_; }
  [[nodiscard]] Eigen::Vector3d TcpPosition() const;
  [[nodiscard]] Eigen::Vector3d CuffPosition() const;
  [[nodiscard]] Eigen::Vector3d RingPosition(int ring) const;
  // Ground truth for the logs: the body region holding the sleeve after the last Write (the one
  // pressed hardest, once the arm feels kCaughtN or more in all), -1 none (kBodyRegions' index).
  static constexpr double kCaughtN = 10.0;
  [[nodiscard]] int CaughtRegion() const;
  // How fast the sleeve (or the robot) slid over the skin after the last Write, at the fastest
  // of its contacts with the person [m/s] (PersonForceMeter::sliding_speed_mps).
  [[nodiscard]] double SkinSlidingSpeed() const { return person_forces_.sliding_speed_mps(); }
  // How far the arm is pushed from the angles its muscles hold (posture plus motions): the
  // largest deflection over the person's joints [rad].
  [[nodiscard]] double PersonPush() const;
  // Share of the dressing path the TCP has covered: the TCP minus the cuff offset projected on
  // the start polyline hand -> wrist -> elbow -> shoulder, as arc length over its length (0 at
  // the hand, 1 at the shoulder; below 0 or above 1 beyond the ends).
  [[nodiscard]] double PathProgress() const;
  // Forward travel along the path since Configure: the sum of PathProgress's rises, as a length;
  // going back (a retraction, a return pass) adds nothing [m].
  [[nodiscard]] double ForwardTravel() const { return forward_travel_m_; }
  [[nodiscard]] const Keypoints& StartKeypoints() const { return start_keypoints_; }
  [[nodiscard]] double time_s() const;
  // Sum of MuJoCo's warning counters for this simulation.
  [[nodiscard]] int WarningCount() const;

  [[nodiscard]] const SimConfig& config() const { return config_; }
  [[nodiscard]] const Posture& posture() const { return posture_; }
  [[nodiscard]] const std::string& scene_xml() const { return xml_; }
  [[nodiscard]] const ScenePlacement& placement() const { return placement_; }
  // For the renderer: read-only views of the live model and data (null before Configure).
  [[nodiscard]] const mjModel* model() const { return model_.get(); }
  [[nodiscard]] const mjData* data() const { return data_.get(); }

 private:
  struct SnagRuntime {
    SnagConfig config;
    SnagStatus status;
    int ring_body = -1;
    int anchor_body = 0;  // 0: world
    int site = -1;
    Eigen::Vector3d attach_local = Eigen::Vector3d::Zero();  // on the ring
    Eigen::Vector3d anchor_local = Eigen::Vector3d::Zero();  // on the anchor body
    double last_length_m = 0.0;
    double help_time_s = 0.0;
    double max_progress_taut = -1e9;
    bool on_robot = false;                                   // anchored on a robot link
    Eigen::Vector3d anchor_force = Eigen::Vector3d::Zero();  // pull on the anchor [N]
    Eigen::Vector3d anchor_point = Eigen::Vector3d::Zero();  // where it acts, world [m]
  };

  void ApplyForces(double t_s);
  void ApplySnagForces(double t_s, double dt_s);
  void UpdateSnags(double dt_s);
  void ActivateSnag(SnagRuntime* snag);
  void ComputeExternalWrench();
  void MeasurePersonForces();
  void FillState();
  void SetGripperTarget(double width_m);
  [[nodiscard]] double GravityTorque(int dof) const;
  [[nodiscard]] Eigen::Vector3d BodyPoint(int body, const Eigen::Vector3d& local) const;

  SimConfig config_;
  Posture posture_;
  std::string xml_;
  ScenePlacement placement_;
  ModelPtr model_;
  DataPtr data_;

  // Looked up once at Configure.
  std::array<int, 7> arm_qpos_{};
  std::array<int, 7> arm_dof_{};
  std::array<int, 7> arm_act_{};
  int gripper_act_ = -1;
  int finger_qpos_ = -1;
  std::array<int, 6> person_act_{};
  std::array<int, 6> person_dof_{};
  std::array<int, 6> person_qpos_{};
  struct PersonMove {
    int joint = 0;  // index into kPersonJoints
    double amplitude_rad = 0.0;
    double start_s = 0.0;  // trial time [s]
    double duration_s = 0.0;
  };
  std::array<PersonMove, kMaxPersonMoves> moves_{};
  int num_moves_ = 0;
  std::array<double, 6> neutral_rad_{};  // the neutral posture minus this one, per joint [rad]
  // The thumb's capsule moved kinematically from pointing out to tucked in (its pose in the
  // hand's frame is model data, as a snag's anchor site is).
  struct ThumbMove {
    int geom = -1;  // person_hand_thumb, -1: no thumb that moves
    Eigen::Vector3d out_pos = Eigen::Vector3d::Zero();
    Eigen::Quaterniond out_quat = Eigen::Quaterniond::Identity();
    Eigen::Vector3d tucked_pos = Eigen::Vector3d::Zero();
    Eigen::Quaterniond tucked_quat = Eigen::Quaterniond::Identity();
    double from = 0.0;  // tuck at the start of the current move [0, 1]
    double to = 0.0;    // at its end
    double start_s = 0.0;
    double duration_s = 1.0;
    double placed = 0.0;  // the tuck the model's pose shows
  };
  ThumbMove thumb_;
  void PlaceThumb();
  std::array<int, 4> keypoint_site_{};  // hand, wrist, elbow, shoulder
  std::array<int, 3> person_body_{};    // upper arm, forearm, hand
  int tcp_site_ = -1;
  int cuff_site_ = -1;
  int hand_body_ = -1;
  int robot_anchor_body_ = -1;
  int weld_ = -1;
  std::vector<int> ring_body_;
  std::vector<double> jacp_, jacr_;  // 3 x nv scratch for the TCP Jacobian
  std::vector<double> snag_qfrc_;    // nv: generalised force of the snags on robot links
  PersonForceMeter person_forces_;

  std::vector<SnagRuntime> snags_;
  Rng rng_;
  WrenchSensorModel sensor_;
  SimPoseSource pose_;

  ArmState state_{};
  Wrench true_wrench_{};
  JointVector tau_ext_{};
  JointVector brake_q_{};
  Keypoints start_keypoints_{};
  std::array<Eigen::Vector3d, 4> path_{};  // start keypoints hand, wrist, elbow, shoulder
  std::array<double, 4> path_arc_m_{};     // arc length at each keypoint [m]
  double path_length_m_ = 1.0;
  double forward_travel_m_ = 0.0;  // ForwardTravel [m]
  double last_progress_ = 0.0;     // PathProgress at the last UpdateSnags
  double start_time_s_ = 0.0;
  int steps_per_tick_ = 1;
  GripperAction last_gripper_ = GripperAction::kNone;
  bool configured_ = false;
  bool running_ = false;
  bool estop_ = false;
  bool helping_ = false;
  int holding_snag_ = -1;
  int bad_qacc_warnings_ = 0;
  std::string last_error_;
};

}  // namespace rad::sim
