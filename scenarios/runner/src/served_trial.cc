#include "rad/runner/served_trial.h"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>

#include "rad/dialogue/dialogue_manager.h"
#include "rad/runner/served_world.h"
#include "rad/runner/session.h"
#include "rad/scenarios/event_json.h"
#include "rad/verification/monitor.h"

namespace rad::runner {

namespace {

// A field of a message from the world, or `fallback` when it is missing or of another type
// (nlohmann's value() would throw).
double NumberOr(const nlohmann::json& j, const char* key, double fallback) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : fallback;
}
std::string StringOr(const nlohmann::json& j, const char* key, const std::string& fallback) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : fallback;
}
bool BoolOr(const nlohmann::json& j, const char* key, bool fallback) {
  const auto it = j.find(key);
  return it != j.end() && it->is_boolean() ? it->get<bool>() : fallback;
}
// The four keypoints of a link message ({"hand": [x, y, z], ...}) into `pose`; false when one is
// missing or not three numbers (those read so far are kept).
bool ReadKeypoints(const nlohmann::json& j, PersonPose* pose) {
  auto point = [&](const char* name, Eigen::Vector3d* v) {
    const auto p = j.find(name);
    if (p == j.end() || !p->is_array() || p->size() != 3) return false;
    for (int a = 0; a < 3; ++a) {
      if (!(*p)[a].is_number()) return false;
      (*v)[a] = (*p)[a].get<double>();
    }
    return true;
  };
  return point("hand", &pose->hand) && point("wrist", &pose->wrist) &&
         point("elbow", &pose->elbow) && point("shoulder", &pose->shoulder);
}

// An index (a snag, a body region): -1 unless a whole number in [-1, 1e6].
int IndexOr(const nlohmann::json& j, const char* key) {
  const double v = NumberOr(j, key, -1.0);
  return v >= -1.0 && v <= 1e6 && v == std::floor(v) ? static_cast<int>(v) : -1;
}

// The control side's rows (the controller's half), sampled as Session samples them: every
// sample period, and at every tick with an event and the tick before it. Allocation-free; the
// world's person forces reach the controller's monitors from here.
class ControlSampler final : public hw::TickObserver {
 public:
  ControlSampler(DressingController* controller, PoseSource* pose, double sample_period_s)
      : controller_(controller),
        pose_(pose),
        period_s_(sample_period_s),
        rows_(std::make_unique<SpscQueue<scenarios::TimeSample, 4096>>()) {}

  void BeforeWrite(const ArmState& state, const ArmCommand& /*command*/) noexcept override {
    RegionForces felt{};
    for (int r = 0; r < kBodyRegionCount; ++r) {
      felt[r] = person_force_n_[r].load(std::memory_order_relaxed);
    }
    controller_->SetPersonForces(felt);  // what the monitors see at the next tick
    const ControllerTelemetry& t = controller_->telemetry();
    scenarios::TimeSample s;
    FillControlSample(state, t, pose_->Latest(state.time_s), &s);
    const bool due = state.time_s + 1e-9 >= next_s_;
    const bool event_tick = t.events > 0;
    if (due) next_s_ += period_s_;
    if (event_tick && previous_valid_ && !previous_logged_) rows_->Push(previous_);
    if (due || event_tick) rows_->Push(s);  // a full queue drops the row, never blocks
    previous_ = s;
    previous_valid_ = true;
    previous_logged_ = due || event_tick;
  }
  bool Pop(scenarios::TimeSample* s) { return rows_->Pop(s); }
  void SetPersonForces(const RegionForces& f) {
    for (int r = 0; r < kBodyRegionCount; ++r) {
      person_force_n_[r].store(f[r], std::memory_order_relaxed);
    }
  }

 private:
  DressingController* controller_;
  PoseSource* pose_;
  double period_s_;
  double next_s_ = 0.0;
  scenarios::TimeSample previous_;
  bool previous_valid_ = false;
  bool previous_logged_ = false;
  std::unique_ptr<SpscQueue<scenarios::TimeSample, 4096>> rows_;
  std::array<std::atomic<double>, kBodyRegionCount> person_force_n_{};
};

// "[12.345 s] who: text", for the console.
std::string Stamped(double t, const char* who, const std::string& text) {
  std::string out = FormatTime(t);
  out.insert(0, 1, '[');
  out.append(" s] ").append(who).append(": ").append(text);
  return out;
}

}  // namespace

PersonLink::PersonLink(const std::string& host, std::uint16_t port, double timeout_s) {
  const std::string where = host + ":" + std::to_string(port);
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found) != 0 ||
      found == nullptr) {
    throw std::runtime_error("person link: cannot resolve " + host);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  // The world may still be starting: try again until the deadline.
  for (;;) {
    fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (::connect(fd_, found->ai_addr, found->ai_addrlen) == 0) break;
    const std::string why = std::strerror(errno);
    ::close(fd_);
    fd_ = -1;
    if (std::chrono::steady_clock::now() >= deadline) {
      ::freeaddrinfo(found);
      std::string message = "person link: nothing answers at " + where;
      message += " (" + why + "); is `rad sim serve --scenario ...` running there?";
      throw std::runtime_error(message);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ::freeaddrinfo(found);
  const int yes = 1;
  ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof(yes));
  // The hello: the first line.
  auto fail = [&](const std::string& why) {
    ::close(fd_);
    fd_ = -1;
    throw std::runtime_error("person link: " + why);
  };
  while (in_.find('\n') == std::string::npos) {
    const auto left =
        std::chrono::duration<double, std::milli>(deadline - std::chrono::steady_clock::now());
    pollfd p{fd_, POLLIN, 0};
    char buf[1024];
    if (left.count() <= 0 || ::poll(&p, 1, static_cast<int>(left.count()) + 1) <= 0) {
      fail("no hello from " + where);
    }
    const ssize_t n = ::recv(fd_, buf, sizeof(buf), 0);
    if (n <= 0) fail(where + " closed the connection");
    in_.append(buf, static_cast<std::size_t>(n));
    if (in_.size() > kMaxLinkLine) fail("no hello from " + where);
  }
  const std::size_t end = in_.find('\n');
  const nlohmann::json hello = nlohmann::json::parse(in_.substr(0, end), nullptr, false);
  in_.erase(0, end + 1);
  if (hello.is_discarded() || !hello.is_object() || StringOr(hello, "type", "") != "hello") {
    fail(where + " does not speak the person link");
  }
  if (NumberOr(hello, "version", -1.0) != kPersonLinkVersion) {
    fail(where + " speaks version " +
         (hello.contains("version") ? hello["version"].dump() : std::string("none")) +
         ", this is " + std::to_string(kPersonLinkVersion));
  }
  set_ = StringOr(hello, "set", "");
  trial_ = StringOr(hello, "trial", "");
  const auto pose = hello.find("start_pose");
  if (pose != hello.end() && pose->is_object()) {
    start_pose_.valid = ReadKeypoints(*pose, &start_pose_);
  }
}

PersonLink::~PersonLink() {
  if (fd_ >= 0) ::close(fd_);
}

void PersonLink::SendLine(const std::string& line) {
  if (!open_) return;
  const std::string out = line + "\n";
  std::size_t sent = 0;
  while (sent < out.size()) {
    const ssize_t n = ::send(fd_, out.data() + sent, out.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) {
      if (n < 0 && errno == EINTR) continue;
      open_ = false;
      return;
    }
    sent += static_cast<std::size_t>(n);
  }
}

void PersonLink::SendStart() { SendLine(R"({"type":"start"})"); }

void PersonLink::SendEvent(const Event& e) {
  SendLine(nlohmann::json({{"type", "event"}, {"event", scenarios::EventToJson(e)}}).dump());
}

bool PersonLink::TakeLine(const std::string& line, std::vector<Said>* said, World* world) {
  const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return false;
  const std::string type = StringOr(j, "type", "");
  if (type == "say" && j.contains("text") && j["text"].is_string()) {
    said->push_back({NumberOr(j, "time_s", 0.0), j["text"].get<std::string>(),
                     StringOr(j, "felt", ""), StringOr(j, "audio", "")});
  } else if (type == "world") {
    World w;
    w.valid = true;
    w.time_s = NumberOr(j, "time_s", 0.0);
    w.progress = NumberOr(j, "progress", 0.0);
    w.sliding_mps = NumberOr(j, "sliding_mps", 0.0);
    w.push_rad = NumberOr(j, "push_rad", 0.0);
    w.holding = IndexOr(j, "holding");
    w.caught_region = IndexOr(j, "caught_region");
    const auto f = j.find("person_force_n");
    if (f != j.end() && f->is_array()) {
      for (std::size_t r = 0; r < f->size() && r < w.person_force_n.size(); ++r) {
        w.person_force_n[r] = (*f)[r].is_number() ? (*f)[r].get<double>() : 0.0;
      }
    }
    const auto pose = j.find("pose");
    if (pose != j.end() && pose->is_object() && pose->contains("stamp_s") &&
        (*pose)["stamp_s"].is_number()) {
      w.pose.stamp_s = (*pose)["stamp_s"].get<double>();
      w.pose.valid = BoolOr(*pose, "valid", false);
      const bool whole = ReadKeypoints(*pose, &w.pose);
      w.pose.valid = w.pose.valid && whole;  // a frame with a missing point is a lost frame
    }
    const auto t = j.find("snag_tension_n");
    if (t != j.end() && t->is_array()) {
      for (const auto& v : *t) w.snag_tension_n.push_back(v.is_number() ? v.get<double>() : 0.0);
    }
    *world = std::move(w);
  } else if (type != "error") {
    return false;
  }
  return true;
}

bool PersonLink::Poll(std::vector<Said>* said, World* world) {
  while (open_) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, 0) <= 0) break;
    char buf[8192];
    const ssize_t n = ::recv(fd_, buf, sizeof(buf), MSG_DONTWAIT);
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) {
      open_ = false;
      break;
    }
    if (n < 0) break;
    in_.append(buf, static_cast<std::size_t>(n));
    if (in_.size() > 64 * kMaxLinkLine) {  // a world that sends no line ends: not the link
      open_ = false;
      break;
    }
  }
  std::size_t start = 0;
  for (std::size_t end = in_.find('\n'); end != std::string::npos; end = in_.find('\n', start)) {
    if (!TakeLine(in_.substr(start, end - start), said, world)) ++malformed_;
    start = end + 1;
  }
  in_.erase(0, start);
  return open_;
}

void LinkedPoseSource::Set(const PersonPose& pose) {
  std::lock_guard lock(m_);
  shared_ = pose;
}

PersonPose LinkedPoseSource::Latest(double /*time_s*/) {
  if (m_.try_lock()) {  // never waits: the control side keeps its copy when it would
    cached_ = shared_;
    m_.unlock();
  }
  return cached_;
}

TrialResult RunServedTrial(const scenarios::TrialSet& set, const scenarios::TrialSpec& trial,
                           const SharedModels& models, const RunOptions& options, ArmBackend* robot,
                           PoseSource* pose, PersonLink* link, const hw::LoopOptions& loop_options,
                           const std::function<void(const std::string&)>& print) {
  const auto wall_start = std::chrono::steady_clock::now();
  TrialResult result;
  auto say = [&](const std::string& line) {
    if (print) print(line);
  };
  try {
    DressingController controller(trial.controller, models.kinematics);
    verification::Monitor monitor(
        models.properties, verification::ConfigConstants(trial.controller, robot->ControlPeriod()));
    controller.AttachMonitor(&monitor);
    RequestQueue requests;
    dialogue::DialogueManager chat(models.classifier, models.dialogue.domain, &requests);
    scenarios::TrialRecord record;
    ArmState state;
    if (robot->Read(&state) != BackendStatus::kOk) {
      throw std::runtime_error("the robot's first state: " + robot->LastError());
    }
    controller.Reset(state);
    LinkedPoseSource camera;
    if (pose == nullptr) pose = &camera;
    ControlSampler sampler(&controller, pose, options.sample_period_s);
    hw::LoopOptions lo = loop_options;
    if (lo.max_duration_s <= 0.0) lo.max_duration_s = trial.time_limit_s + options.abort_grace_s;
    hw::RealtimeLoop loop(robot, &controller, pose, &requests, lo);
    loop.set_observer(&sampler);

    double now_s = state.time_s;  // the newest row's time, the driver's clock [s]
    bool limit_hit = false;
    bool world_gone = false;
    double camera_stamp_s = -1.0;  // the newest camera frame handed over [s]
    PersonLink::World world;
    std::vector<PersonLink::Said> said;
    auto robot_says = [&](double t, const std::vector<std::string>& lines) {
      for (const std::string& line : lines) {
        record.chat.push_back({t, "robot", line});
        say(Stamped(t, "robot", line));
      }
    };
    auto drain_rows = [&] {
      scenarios::TimeSample s;
      while (sampler.Pop(&s)) {
        // The world's half: its newest report (10 ms apart, a few ms old).
        s.person_force_n = world.person_force_n;
        s.caught_region = world.caught_region;
        s.skin_sliding_mps = world.sliding_mps;
        s.snag_tensions_n = world.snag_tension_n;
        now_s = s.time_s;
        record.samples.push_back(std::move(s));
      }
    };
    link->SendStart();
    const hw::LoopStats stats = loop.Run(
        [&](const Event& e) {
          record.events.push_back(e);
          robot_says(e.time_s, chat.OnEvent(e));
          link->SendEvent(e);
        },
        [&] {
          drain_rows();
          said.clear();
          if (!link->Poll(&said, &world) && !world_gone) {
            world_gone = true;  // nobody there to free a snag or answer: end it the safe way
            say("the served world closed the person link: aborting");
            requests.Push(Request::kAbort);
          }
          sampler.SetPersonForces(world.person_force_n);
          // Each frame once, as a camera delivers it (stamps come on the 1 ms tick).
          if (world.pose.stamp_s > camera_stamp_s + 0.5e-3) {
            camera_stamp_s = world.pose.stamp_s;
            camera.Set(world.pose);
          }
          for (const PersonLink::Said& s : said) {
            std::string text = s.text;
            dialogue::Heard heard;
            if (!s.audio.empty()) {  // a recording: heard here, as the replay hears it
              if (!options.listen) {
                say("a recorded phrase (" + s.audio + ") went unheard: no speech recognition");
                continue;
              }
              try {
                text = options.listen(s.audio, &heard);
              } catch (const std::exception& e) {
                say(std::string("a recorded phrase went unheard: ") + e.what());
                continue;
              }
              if (text.empty()) continue;  // silence
            }
            record.chat.push_back({now_s, "participant", text, s.felt});
            say(Stamped(now_s, "participant", text));
            const dialogue::Turn turn = s.audio.empty() ? chat.OnUserText(now_s, text)
                                                        : chat.OnUserSpeech(now_s, text, heard);
            if (!turn.reply.empty()) robot_says(now_s, {turn.reply});
          }
          EnforceTimeLimit(now_s, trial, options.abort_grace_s, &limit_hit, &requests);
        });
    drain_rows();
    result.record = record;
    result.summary = scenarios::WriteTrialOutputs(options.out_dir, set, trial, record,
                                                  &models.properties, true, &result.verdict);
    const std::filesystem::path dir = options.out_dir / set.name / trial.id;
    scenarios::WriteFileAtomic(dir / "dialogue.jsonl", FormatDialogueJsonl(chat.log()));
    hw::WriteLatencyJson(stats, (dir / "latency.json").string());
    say(hw::Summary(stats));
    if (stats.stop_reason == hw::StopReason::kBackendFault ||
        stats.stop_reason == hw::StopReason::kBackendException) {
      result.error = "the loop stopped: " + std::string(hw::ToString(stats.stop_reason)) +
                     (stats.stop_message.empty() ? "" : " (" + stats.stop_message + ")");
    }
  } catch (const std::exception& e) {
    result.error = e.what();
  }
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace rad::runner
