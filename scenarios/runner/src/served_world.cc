#include "rad/runner/served_world.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <utility>

#include "rad/runner/trial_runner.h"
#include "rad/scenarios/event_json.h"

namespace rad::runner {

namespace {

using scenarios::ParticipantAction;

void CloseFd(int* fd) {
  if (*fd >= 0) ::close(*fd);
  *fd = -1;
}

// A finite number, or null: JSON has no NaN.
nlohmann::json Num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

// The person's four keypoints as the link carries them: {"hand": [x, y, z], ...} [m].
nlohmann::json KeypointsJson(const Eigen::Vector3d& hand, const Eigen::Vector3d& wrist,
                             const Eigen::Vector3d& elbow, const Eigen::Vector3d& shoulder) {
  auto point = [](const Eigen::Vector3d& v) {
    return nlohmann::json{Num(v.x()), Num(v.y()), Num(v.z())};
  };
  return {{"hand", point(hand)},
          {"wrist", point(wrist)},
          {"elbow", point(elbow)},
          {"shoulder", point(shoulder)}};
}

}  // namespace

ServedWorld::ServedWorld(const scenarios::TrialSet& set, const scenarios::TrialSpec& trial,
                         const ServedWorldOptions& options)
    : set_name_(set.name),
      trial_(trial),
      options_(options),
      sim_(BuildSimConfig(set, trial, options_.models_dir)) {
  person_ = MakeSimulatedPerson(trial_, SegmentLengths(sim_.config()));
}

ServedWorld::~ServedWorld() { StopLink(); }

BackendStatus ServedWorld::Read(ArmState* state) {
  const BackendStatus status = sim_.Read(state);
  PersonPeriod(state->time_s);
  return status;
}

void ServedWorld::PersonPeriod(double sim_time_s) {
  // The trial's clock: control periods since the driver said start (the robot's own clock may
  // restart with each motion).
  if (trial_s_ >= 0.0) trial_s_ += sim_.ControlPeriod();
  std::deque<Inbound> inbox;  // empty: constructed only when something came
  {
    std::lock_guard lock(m_);
    if (!inbox_.empty()) inbox.swap(inbox_);
  }
  for (Inbound& in : inbox) {
    if (in.start) {
      if (trial_s_ < 0.0) {
        trial_s_ = 0.0;
        person_->Start(0.0);
      }
    } else if (trial_s_ >= 0.0) {
      in.event.time_s = trial_s_;  // the world's clock, not the driver's
      person_->OnEvent(in.event);
    }
  }
  if (trial_s_ < 0.0) return;  // the participant waits for the trial
  const double time_s = trial_s_;
  const WorldReport report = ReportWorld(sim_, time_s);
  person_->OnWorld(report);
  for (const ParticipantAction& a : person_->Poll(time_s)) {
    switch (a.kind) {
      case ParticipantAction::Kind::kSay: {
        bool silent = false;
        for (const scenarios::FaultSpec& f : trial_.faults) {
          silent = silent || (f.kind == scenarios::FaultKind::kChatSilence && f.ActiveAt(time_s));
        }
        std::lock_guard lock(m_);
        if (silent || !connected_) {
          ++stats_.unheard;
        } else {
          ++stats_.says;
        }
        if (options_.log) {
          options_.log("participant (" + FormatTime(time_s) + " s): " + a.text +
                       (silent       ? "  [unheard: chat silence]"
                        : connected_ ? ""
                                     : "  [unheard: no driver on the person link]"));
        }
        if (silent || !connected_) break;
        nlohmann::json j = {{"type", "say"}, {"time_s", RoundToTick(time_s)}, {"text", a.text}};
        if (scenarios::IsAudioPhrase(a.text)) {  // a recording: the driver transcribes it
          j["text"] = "";
          j["audio"] = scenarios::AudioPhrasePath(a.text, trial_.source_file);
        }
        if (!a.cause.empty()) j["felt"] = a.cause;
        outbox_.push_back(j.dump());
        break;
      }
      case ParticipantAction::Kind::kFreeSnag:
        if (a.snag >= 0 && a.snag < num_snags_) sim_.ReleaseSnag(a.snag);
        break;
      case ParticipantAction::Kind::kPressEmergencyStop:
        if (options_.log) options_.log("participant presses the emergency stop");
        sim_.PressEmergencyStop();
        break;
      case ParticipantAction::Kind::kMoveArm:
        if (a.region >= 0 && a.region < kBodyRegionCount) {
          sim_.MovePersonTowardNeutral(kBodyRegions[a.region].region, a.fraction, a.duration_s);
        }
        break;
    }
  }
  if (time_s + 1e-9 < next_report_s_) return;
  next_report_s_ = time_s + options_.report_period_s;
  if (!driver_connected()) return;
  // Built outside the lock: the link's thread only waits for the finished line.
  nlohmann::json forces = nlohmann::json::array();
  for (const double f : report.person_forces_n) forces.push_back(Num(f));
  nlohmann::json tensions = nlohmann::json::array();
  for (int i = 0; i < num_snags_; ++i) tensions.push_back(Num(sim_.Snag(i).tension_n));
  // The camera's newest frame, its stamp on the trial's clock (the simulator's may have restarted).
  const PersonPose cam = sim_.pose_source().Latest(sim_time_s);
  nlohmann::json pose = {{"valid", cam.valid}};
  if (cam.stamp_s >= 0.0) {
    pose = KeypointsJson(cam.hand, cam.wrist, cam.elbow, cam.shoulder);
    pose["valid"] = cam.valid;
    // On the tick, so that the driver sees each frame once whatever the clocks' rounding.
    pose["stamp_s"] = RoundToTick(time_s - (sim_time_s - cam.stamp_s));
  }
  const nlohmann::json j = {{"type", "world"},
                            {"time_s", RoundToTick(time_s)},
                            {"progress", Num(report.progress)},
                            {"person_force_n", forces},
                            {"sliding_mps", Num(report.sliding_speed_mps)},
                            {"push_rad", Num(report.person_push_rad)},
                            {"holding", report.holding},
                            {"caught_region", sim_.CaughtRegion()},
                            {"snag_tension_n", tensions},
                            {"pose", pose}};
  std::string line = j.dump();
  std::lock_guard lock(m_);
  if (!connected_) return;  // the driver left meanwhile
  outbox_.push_back(std::move(line));
  ++stats_.reports;
}

bool ServedWorld::TakeLine(const std::string& line, std::string* error) {
  auto refuse = [&](const std::string& why) {
    *error = why;
    std::lock_guard lock(m_);
    ++stats_.refused;
    return false;
  };
  const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return refuse("not a JSON object");
  const auto type = j.find("type");
  if (type == j.end() || !type->is_string()) return refuse("no \"type\" string");
  Inbound in;
  if (*type == "start") {
    in.start = true;
  } else if (*type == "event") {
    const auto e = j.find("event");
    if (e == j.end() || !e->is_object())
      return refuse("an event message needs an \"event\" object");
    try {
      in.event = scenarios::EventFromJson(*e);
    } catch (const std::exception& ex) {
      return refuse(std::string("bad event: ") + ex.what());
    }
  } else {
    return refuse("unknown message type \"" + type->dump() + "\"");
  }
  std::lock_guard lock(m_);
  ++stats_.lines_in;
  inbox_.push_back(in);
  return true;
}

PersonLinkStats ServedWorld::stats() const {
  std::lock_guard lock(m_);
  return stats_;
}

void ServedWorld::StartLink() {
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  const int yes = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(options_.link_port);
  const std::string where = options_.bind_address + ":" + std::to_string(options_.link_port);
  if (::inet_pton(AF_INET, options_.bind_address.c_str(), &a.sin_addr) != 1) {
    CloseFd(&listen_fd_);
    throw std::runtime_error("person link: not an IPv4 address: " + options_.bind_address);
  }
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof(a)) != 0 ||
      ::listen(listen_fd_, 1) != 0) {
    const std::string why = std::strerror(errno);
    CloseFd(&listen_fd_);
    throw std::runtime_error("person link: cannot listen on " + where + ": " + why);
  }
  socklen_t len = sizeof(a);
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
  stop_ = false;
  link_thread_ = std::thread([this] { LinkThread(); });
}

void ServedWorld::StopLink() noexcept {
  stop_ = true;
  if (link_thread_.joinable()) link_thread_.join();
  CloseFd(&listen_fd_);
}

void ServedWorld::LinkThread() {
  int client = -1;
  std::string in;   // bytes of the line being received
  std::string out;  // bytes not yet sent
  auto drop = [&](const std::string& why) {
    if (client < 0) return;
    CloseFd(&client);
    in.clear();
    out.clear();
    std::lock_guard lock(m_);
    connected_ = false;
    outbox_.clear();
    if (options_.log) options_.log("person link: driver gone (" + why + ")");
  };
  while (!stop_) {
    {
      std::lock_guard lock(m_);
      while (!outbox_.empty()) {
        out += outbox_.front();
        out += '\n';
        outbox_.pop_front();
      }
    }
    pollfd fds[2] = {{listen_fd_, POLLIN, 0},
                     {client, static_cast<short>(POLLIN | (out.empty() ? 0 : POLLOUT)), 0}};
    // [ms]: how soon Stop and new lines to send are seen.
    if (::poll(fds, 2, 5) < 0 && errno != EINTR) break;
    // The driver's lines in, the world's lines out.
    const auto serve_client = [&] {
      if ((fds[1].revents & (POLLERR | POLLHUP | POLLNVAL)) != 0 &&
          (fds[1].revents & POLLIN) == 0) {
        drop("connection closed");
        return;
      }
      if ((fds[1].revents & POLLIN) != 0) {
        char buf[4096];
        const ssize_t n = ::recv(client, buf, sizeof(buf), 0);
        if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) {
          drop(n == 0 ? "connection closed" : std::strerror(errno));
          return;
        }
        for (ssize_t k = 0; k < n; ++k) {
          if (buf[k] != '\n') {
            in.push_back(buf[k]);
            continue;
          }
          std::string error;
          if (!in.empty() && in != "\r" && !TakeLine(in, &error)) {
            out += nlohmann::json({{"type", "error"}, {"message", error}}).dump() + "\n";
          }
          in.clear();
        }
        if (in.size() > kMaxLinkLine) {
          drop("a line longer than " + std::to_string(kMaxLinkLine) + " bytes");
          return;
        }
      }
      if (!out.empty()) {
        const ssize_t n = ::send(client, out.data(), out.size(), MSG_NOSIGNAL);
        if (n > 0) {
          out.erase(0, static_cast<std::size_t>(n));
        } else if (n < 0 && errno != EAGAIN && errno != EINTR) {
          drop(std::strerror(errno));
        }
        // A driver that reads nothing: the world does not buffer without bound [bytes].
        if (out.size() > 64 * kMaxLinkLine) drop("the driver stopped reading");
      }
    };
    if (client >= 0) serve_client();
    // After the client's own lines: a driver that just left makes room for the next.
    if ((fds[0].revents & POLLIN) != 0) {
      const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);
      if (fd >= 0 && client >= 0) {
        ::close(fd);  // one driver at a time
      } else if (fd >= 0) {
        client = fd;
        const int yes = 1;
        ::setsockopt(client, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof(yes));
        const sim::Keypoints& k = sim_.StartKeypoints();  // fixed after Configure
        out = nlohmann::json({{"type", "hello"},
                              {"version", kPersonLinkVersion},
                              {"set", set_name_},
                              {"trial", trial_.id},
                              {"start_pose", KeypointsJson(k.hand, k.wrist, k.elbow, k.shoulder)}})
                  .dump() +
              "\n";
        std::lock_guard lock(m_);
        connected_ = true;
        ++stats_.connections;
        if (options_.log) options_.log("person link: a driver connected");
      }
    }
  }
  CloseFd(&client);
}

}  // namespace rad::runner
