#include "rad/runner/trial_runner.h"

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <vector>

#include "rad/common/config_error.h"
#include "rad/controller/dressing_controller.h"
#include "rad/dialogue/dialogue_manager.h"
#include "rad/render/camera_preset.h"
#include "rad/render/clip_recorder.h"
#include "rad/render/hud.h"
#include "rad/render/offscreen_renderer.h"
#include "rad/render/png_writer.h"
#include "rad/runner/session.h"
#include "rad/scenarios/participant.h"
#include "rad/sim/rng.h"
#include "rad/sim/sim_backend.h"

namespace rad::runner {

namespace fs = std::filesystem;
using scenarios::ReleaseRule;
using scenarios::SnagSpec;
using scenarios::TrialSet;
using scenarios::TrialSpec;

RenderMode ParseRenderMode(const std::string& name) {
  if (name == "none") return RenderMode::kNone;
  if (name == "stills") return RenderMode::kStills;
  if (name == "video") return RenderMode::kVideo;
  throw std::invalid_argument("--render must be none, stills or video, not '" + name + "'");
}

std::shared_ptr<const SharedModels> SharedModels::Load(const std::string& models_dir,
                                                       const std::string& properties_file) {
  auto properties = verification::LoadPropertySet(
      properties_file.empty() ? models_dir + "/" + verification::kShippedPropertiesFile
                              : properties_file);
  auto data = dialogue::LoadDialogueData(models_dir + "/dialogue");
  auto classifier = dialogue::IntentClassifier::Train(data.nlu, data.config);
  return std::make_shared<const SharedModels>(
      SharedModels{PandaKinematics::FromUrdfFile(models_dir + "/panda.urdf"), std::move(data),
                   std::move(classifier), std::move(properties)});
}

namespace {

sim::SnagConfig ToSimSnag(const SnagSpec& spec, int index, const std::array<double, 3>& lengths,
                          const scenarios::ParticipantSpec& participant) {
  sim::SnagConfig s;
  s.name = "snag" + std::to_string(index);
  s.ring = 1;  // next to the held opening: the fabric pulls on the gripper directly
  s.trigger_time_s = -1.0;
  const double share = spec.where.PathShare(lengths);
  s.trigger_progress = spec.where.Relative() ? -1.0 : share;
  s.trigger_after_previous_m = spec.where.after_previous_m;
  s.fixing_time_s = spec.fixing_time_s >= 0.0 ? spec.fixing_time_s : participant.fixing_time_s;
  s.breakaway_n = spec.breakaway_n;
  if (spec.kind == scenarios::SnagKind::kDirectForce) {
    s.kind = sim::SnagKind::kDirectForce;
    const double d = std::max(spec.duration_s, 0.01);
    s.profile_s_n = {{0.0, 0.0}, {0.2 * d, spec.force_n}, {0.8 * d, spec.force_n}, {d, 0.0}};
    s.release = sim::SnagRelease::kNever;
    return s;
  }
  s.kind = sim::SnagKind::kFabricCaught;
  const double hand_forearm = (lengths[0] + lengths[1]) / (lengths[0] + lengths[1] + lengths[2]);
  switch (spec.anchor) {
    case scenarios::SnagAnchor::kRobot:
      s.anchor = sim::SnagAnchor::kRobot;
      break;
    case scenarios::SnagAnchor::kWorld:
      s.anchor = sim::SnagAnchor::kWorld;
      break;
    case scenarios::SnagAnchor::kLimb:  // the segment under that part of the path
      if (spec.where.Relative()) {
        s.anchor = sim::SnagAnchor::kLimb;  // where that is is known when it catches
      } else {
        s.anchor = share < hand_forearm ? sim::SnagAnchor::kForearm : sim::SnagAnchor::kUpperArm;
      }
      break;
  }
  s.stiffness_n_per_m = spec.stiffness_n_per_m;
  s.slack_m = spec.slack_m;
  switch (spec.release) {
    case ReleaseRule::kPerson:
      s.release = sim::SnagRelease::kPersonHelp;  // freed by the runner when the person does it
      break;
    case ReleaseRule::kRetract:
      s.release = sim::SnagRelease::kRetraction;
      if (spec.retract_distance_m > 0.0) s.retract_distance_m = spec.retract_distance_m;
      s.release_probability = spec.release_probability > 0.0 ? spec.release_probability : 1.0;
      break;
    case ReleaseRule::kNever:
      s.release = sim::SnagRelease::kNever;
      break;
  }
  return s;
}

}  // namespace

std::array<double, 3> SegmentLengths(const sim::SimConfig& c) {
  return {c.person.hand_length_m / 2.0, c.person.forearm_length_m, c.person.upper_arm_length_m};
}

sim::SimConfig BuildSimConfig(const TrialSet& set, const TrialSpec& trial,
                              const std::string& models_dir) {
  const std::string shipped = models_dir + "/scene/sim.yaml";
  YAML::Node node = MergeYaml(LoadYamlFile(shipped), set.sim);
  sim::SimConfig c =
      sim::SimConfigFromString(scenarios::EmitYaml(node), set.source_file + " (sim)", models_dir);
  c.seed = trial.seed;
  c.person.posture = trial.participant.posture;
  c.cuff_offset_m = trial.controller.motion.cuff_offset_m;
  const auto lengths = SegmentLengths(c);
  c.snags.clear();
  for (std::size_t i = 0; i < trial.snags.size(); ++i) {
    c.snags.push_back(ToSimSnag(trial.snags[i], static_cast<int>(i), lengths, trial.participant));
  }
  const double amp = trial.participant.arm_motion_amplitude_m / c.person.upper_arm_length_m;
  if (trial.participant.arm_motion == "drift" && amp != 0.0) {
    c.motions.push_back({"shoulder_abduction", 5.0, 30.0, amp});  // slow: a drift [rad]
  } else if (trial.participant.arm_motion == "sway" && amp != 0.0) {
    c.motions.push_back({"shoulder_horizontal_flexion", 4.0, 2.0, amp});
    c.motions.push_back({"shoulder_horizontal_flexion", 12.0, 2.0, -amp});
  }
  if (trial.participant.pose_error_m > 0.0 && trial.participant.pose_error_toward == "thumb") {
    c.pose_sensor.bias_toward_thumb_m = trial.participant.pose_error_m;  // the sim knows the hand
  } else if (trial.participant.pose_error_m > 0.0) {
    // Its own stream of the trial's seed: the direction never shifts the simulator's draws.
    sim::Rng rng(trial.seed ^ 0x5A17E5C0FFEEULL);
    Eigen::Vector3d dir(rng.Normal(), rng.Normal(), rng.Normal());
    dir = dir.norm() > 1e-9 ? dir.normalized() : Eigen::Vector3d::UnitX();
    for (int k = 0; k < 3; ++k) c.pose_sensor.bias_m[k] = trial.participant.pose_error_m * dir[k];
  }
  c.models_dir = models_dir;
  return c;
}

namespace {

// Key events that deserve a still.
bool StillWorthy(const Event& e) {
  switch (e.type()) {
    case EventType::kSnagEscalated:
    case EventType::kComplianceOn:
    case EventType::kRecoveryAttempt:
    case EventType::kAbortStarted:
    case EventType::kSafePoseReached:
    case EventType::kHomeReached:
    case EventType::kEmergencyStop:
    case EventType::kWaypointReached:
      return true;
    case EventType::kStateChanged:
      return IsTerminal(e.As<ev::StateChanged>()->state);
    default:
      return false;
  }
}

constexpr int kPaperStillWidth = 1920;   // pixels
constexpr int kPaperStillHeight = 1080;  // pixels

class Renders {
 public:
  Renders(const RunOptions& o, const sim::SimBackend& sim, const fs::path& dir)
      : mode_(o.render), dir_(dir) {
    if (mode_ == RenderMode::kNone) return;
    const auto presets = render::LoadCameraPresets(
        o.models_dir.empty() ? render::DefaultCameraFile() : o.models_dir + "/render/cameras.yaml");
    camera_ = render::FindCamera(presets, o.camera);
    render::RenderOptions ro;
    ro.quality = render::ParseRenderQuality(o.quality);
    ro.log = [](const std::string&) {};  // logged once by the program, not per trial
    if (mode_ == RenderMode::kVideo) {
      render::ClipOptions co;
      co.render = ro;
      co.camera = camera_;
      fs::create_directories(dir_);
      clip_ = std::make_unique<render::ClipRecorder>(*sim.model(), (dir_ / "video.mp4").string(),
                                                     co, sim.time_s());
    } else {
      // A paper still is a figure: full HD (the video keeps the cheaper default size).
      if (ro.quality == render::RenderQuality::kPaper) {
        ro.width = kPaperStillWidth;
        ro.height = kPaperStillHeight;
      }
      renderer_ = std::make_unique<render::OffscreenRenderer>(*sim.model(), ro);
    }
  }
  void Frame(const sim::SimBackend& sim, const render::HudInfo& hud) {
    if (clip_) clip_->Capture(*sim.data(), &hud);
  }
  void Still(const sim::SimBackend& sim, const render::HudInfo& hud, const Event& e) {
    if (!renderer_) return;
    const int n = ++stills_;
    char name[96];
    std::snprintf(name, sizeof(name), "still_%03d_%07.3fs_%s.png", n, RoundToTick(e.time_s),
                  std::string(ToString(e.type())).c_str());
    fs::create_directories(dir_ / "stills");
    render::WritePng(renderer_->Render(*sim.data(), camera_, &hud),
                     (dir_ / "stills" / name).string());
  }
  void Finish() {
    if (clip_) clip_->Finish();
  }

 private:
  RenderMode mode_;
  fs::path dir_;
  render::CameraPreset camera_;
  std::unique_ptr<render::ClipRecorder> clip_;
  std::unique_ptr<render::OffscreenRenderer> renderer_;
  int stills_ = 0;
};

}  // namespace

std::string FormatDialogueJsonl(const std::vector<dialogue::Turn>& turns) {
  std::string out;
  for (const auto& t : turns) {
    nlohmann::json j;
    j["time_s"] = RoundToTick(t.time_s);
    j["speaker"] = t.speaker == dialogue::Turn::Speaker::kPerson ? "participant" : "robot";
    j["text"] = t.text;
    j["intent"] = t.intent;
    j["confidence"] = t.confidence;
    // Only when found (a pain report's body_part...), so turns without any read as before.
    if (!t.entities.empty()) {
      nlohmann::json entities = nlohmann::json::array();
      for (const auto& e : t.entities) {
        entities.push_back({{"entity", e.entity},
                            {"value", e.value},
                            {"start", e.start},
                            {"end", e.end},
                            {"confidence_entity", e.confidence}});
      }
      j["entities"] = std::move(entities);
    }
    j["context"] = t.context;
    j["response"] = t.response;
    j["reply"] = t.reply;
    j["request"] = t.request ? std::string(ToString(*t.request)) : std::string();
    j["queued"] = t.queued;
    if (t.heard) {  // spoken: the recording, what was heard, what the spotter caught
      j["audio"] = t.heard->audio;
      j["transcript"] = t.heard->transcript;
      j["asr_confidence"] = t.heard->confidence;
      j["safety_words"] = t.heard->safety_words;
    }
    out += j.dump() + "\n";
  }
  return out;
}

namespace {

// Stills at key events and the video, beside the recorder; the HUD shows the last line said.
// A still waits for the end of its tick (before the physics step, so the scene is the event's):
// the robot's answer to the event and the participant's reply come after the event itself.
class RenderHooks final : public SessionHooks {
 public:
  RenderHooks(Renders* renders, const Session* session) : renders_(renders), session_(session) {}
  void OnEvent(const Event& e) override {
    if (StillWorthy(e)) pending_stills_.push_back(e);
  }
  // Stamped with the time it was said: at an event nobody answers at once (a snag escalating
  // pauses the robot before it speaks) the latest line can be from long before.
  void OnChat(const scenarios::ChatLine& line) override {
    char stamp[32];
    std::snprintf(stamp, sizeof(stamp), "[%.1f s] ", line.time_s);
    last_chat_ = stamp + std::string(line.speaker == "robot" ? "robot: " : "you: ") + line.text;
  }
  void BeforeWrite(double /*time_s*/) override {
    for (const Event& e : pending_stills_) renders_->Still(session_->sim(), Hud(), e);
    pending_stills_.clear();
    renders_->Frame(session_->sim(), Hud());
  }

 private:
  render::HudInfo Hud() const {
    const ControllerTelemetry& t = session_->controller().telemetry();
    return {session_->state().time_s, t.force_n, std::string(ToString(t.state)), last_chat_,
            FeltForce(session_->sim().PersonForces())};
  }
  Renders* renders_;
  const Session* session_;
  std::string last_chat_;
  std::vector<Event> pending_stills_;
};

}  // namespace

TrialResult RunTrial(const TrialSet& set, const TrialSpec& trial, const SharedModels& models,
                     const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  TrialResult result;
  try {
    Session session(set, trial, models, options);
    // Stills and video need the simulator, so they join the session once it is built.
    std::unique_ptr<Renders> renders;
    std::unique_ptr<RenderHooks> hooks;
    if (options.render != RenderMode::kNone) {
      renders = std::make_unique<Renders>(options, session.sim(),
                                          options.out_dir / set.name / session.trial().id);
      hooks = std::make_unique<RenderHooks>(renders.get(), &session);
      session.set_hooks(hooks.get());
    }
    session.Begin();
    while (session.Step()) {
    }
    if (renders) renders->Finish();
    session.End();
    session.WriteOutputs(set, &result);
  } catch (const std::exception& e) {
    result.error = e.what();
  }
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace rad::runner
