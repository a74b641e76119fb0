// FaultInjectingBackend: wraps any ArmBackend (and its pose source) with the faults of a
// robustness trial, the way a failing sensor, camera or stop button would: the controller only
// ever sees the corrupted readings. It sits beside LossyBackend (lost packets, reflexes) and works
// the same under every loop: the batch replay, `rad chat`, and the real-time thread of
// `rad run --realtime`. Read, Write and Latest are allocation-free.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "rad/controller/arm_backend.h"
#include "rad/controller/person_pose.h"

namespace rad::hw {

struct InjectedFault {
  enum class Kind : std::uint8_t {
    kForceNan,       // the force reading is NaN
    kForceInf,       // the force reading is +Inf
    kForceStuck,     // the force reading freezes at its value when the fault starts
    kForceDropout,   // the force reading is zero
    kForceBiasStep,  // `value` N added to the force reading along z
    kPoseLoss,       // the camera loses the person
    kPoseJump,       // every keypoint jumps by `value` m along y
    kEmergencyStop,  // the stop button is pressed at `at_s`
  };
  Kind kind = Kind::kForceNan;
  double at_s = 0.0;        // backend time when it starts [s]
  double duration_s = 1.0;  // how long it lasts; <= 0: to the end [s]
  double value = 0.0;       // kForceBiasStep [N], kPoseJump [m]
  [[nodiscard]] bool ActiveAt(double t) const {
    return t >= at_s && (duration_s <= 0.0 || t < at_s + duration_s);
  }
};

class FaultInjectingBackend final : public ArmBackend {
 public:
  // @pre `inner` and `inner_pose` outlive this object. `press_emergency_stop` is the inner
  // backend's own stop button (the simulator's), pressed on the first Read at or after an
  // emergency-stop fault's time; without one the decorator stops the inner backend itself and
  // reports the user stop from then on, as the arm does.
  FaultInjectingBackend(ArmBackend* inner, PoseSource* inner_pose,
                        std::vector<InjectedFault> faults,
                        std::function<void()> press_emergency_stop = {});

  void Configure() override { inner_->Configure(); }
  void Start() override { inner_->Start(); }
  BackendStatus Read(ArmState* state) override;
  BackendStatus Write(const ArmCommand& command) override;
  void Stop() noexcept override { inner_->Stop(); }
  [[nodiscard]] double ControlPeriod() const override { return inner_->ControlPeriod(); }
  [[nodiscard]] std::string LastError() const override { return inner_->LastError(); }

  // The camera through the pose faults.
  [[nodiscard]] PoseSource& pose_source() { return pose_; }
  [[nodiscard]] bool emergency_stop_pressed() const { return estop_done_; }

 private:
  class FaultyPose final : public PoseSource {
   public:
    FaultyPose(PoseSource* inner, const std::vector<InjectedFault>* faults)
        : inner_(inner), faults_(faults) {}
    PersonPose Latest(double time_s) override;

   private:
    PoseSource* inner_;
    const std::vector<InjectedFault>* faults_;
  };

  ArmBackend* inner_;
  std::vector<InjectedFault> faults_;
  std::function<void()> press_emergency_stop_;
  FaultyPose pose_;
  std::vector<Wrench> stuck_;  // per fault: the reading a kForceStuck froze at
  std::vector<char> stuck_set_;
  bool estop_done_ = false;
  bool self_stopped_ = false;  // stopped by the decorator (no stop button of the inner backend)
};

}  // namespace rad::hw
