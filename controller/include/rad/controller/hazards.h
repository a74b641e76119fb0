// The built-in hazard detectors, in the order the controller runs them each tick: pose loss, the
// force sensor (feeds the force monitor, reports a stream gone invalid or frozen), force bands
// (snag start, escalation, resolution), pain reports (the person's, as requests). Each emits
// through the controller's EventSink or asks the controller to respond.
#pragma once

#include "rad/controller/controller_config.h"
#include "rad/controller/event_sink.h"
#include "rad/controller/hazard.h"
#include "rad/controller/snag_tracker.h"

namespace rad {

// Keypoints older than `pose_timeout_s` while the path needs them: a sensor_fault (a = 1) once
// per loss, and an abort after `pose_abort_s`.
class PoseLossHazard final : public Hazard {
 public:
  PoseLossHazard(double abort_after_s, EventSink& sink)
      : abort_after_s_(abort_after_s), sink_(sink) {}
  void Reset() override { reported_ = false; }
  void Check(const HazardInput& in, HazardResponse& respond) override;

 private:
  double abort_after_s_;  // [s]
  EventSink& sink_;
  bool reported_ = false;
};

// Feeds the wrench to the force monitor; more than `max_invalid_samples` invalid or
// `max_frozen_samples` bit-identical readings: a sensor_fault (a = 0 invalid, 2 frozen) and,
// unless the strategy ignores hazards, an abort.
class ForceSensorHazard final : public Hazard {
 public:
  ForceSensorHazard(ForceMonitor& force, EventSink& sink, bool aborts)
      : force_(force), sink_(sink), aborts_(aborts) {}
  void Reset() override { sample_ = {}; }
  void Check(const HazardInput& in, HazardResponse& respond) override;
  // This tick's classified reading.
  [[nodiscard]] const ForceMonitor::Sample& sample() const { return sample_; }

 private:
  ForceMonitor& force_;
  EventSink& sink_;
  bool aborts_;
  ForceMonitor::Sample sample_;
};

// Band crossings (band_crossed), snags starting above the potential band and escalating above
// the hazardous one; a hazardous crossing stops the motion in the same tick unless the strategy
// ignores hazards. A snag that never escalated (or any, for such a strategy) ends when the force
// is back in the normal band.
class ForceBandHazard final : public Hazard {
 public:
  ForceBandHazard(const ForceSensorHazard& sensor, SnagTracker& snags, EventSink& sink, bool stops)
      : sensor_(sensor), snags_(snags), sink_(sink), stops_(stops) {}
  void Check(const HazardInput& in, HazardResponse& respond) override;

 private:
  const ForceSensorHazard& sensor_;
  SnagTracker& snags_;
  EventSink& sink_;
  bool stops_;
};

// The person's pain reports. report_pain: hold and ask "gentler or abort". more_gentle: hold (from
// dressing motion) and lower the speed factor by `speed_step`, asking whether that is better; a
// factor that would fall below `min_speed_factor` aborts (minimum_speed) instead. Which states
// hear the reports, and whether pain.enabled lets them through, is kRequestTable's.
class PainReportHazard final : public Hazard {
 public:
  explicit PainReportHazard(const PainConfig& pain) : pain_(pain) {}
  // Nothing to watch between reports: the person's word is the reading.
  void Check(const HazardInput& /*in*/, HazardResponse& /*respond*/) override {}
  void OnReport(Request report, const HazardInput& in, HazardResponse& respond) override;

 private:
  PainConfig pain_;
};

}  // namespace rad
