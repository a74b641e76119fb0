// A session as a live ROS 1 node (rad ros): the topics of a trial bag (trial_bag.h), published as
// the trial runs, stamped with the wall-clock time at the start plus the simulated time, and
//   /rad/robot_says     std_msgs/String  out  the robot's words, plain text
//   /rad/person_says    std_msgs/String  in   the person's words, to the chatbot
//   /rad/request        std_msgs/String  in   a request by name (abort, pause, ...), to the
//                                             controller directly, as a Rasa action would
//   /snag_recovery      std_msgs/Bool    in   true: the robot tries to free a snag itself (the
//                                             paper's action_snag_recover publishes this)
// and the paper's parameters on the master: /rad/force_thresholds/{potential_snag_n,hazardous_n}
// at the start, /rad/state and /rad/snag_detected as they change.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rad/controller/force_monitor.h"
#include "rad/controller/kinematics.h"
#include "rad/scenarios/writers.h"

namespace rad::ros {

namespace detail {
class Link;
}

struct NodeOptions {
  std::string master_uri;  // empty: ROS_MASTER_URI, else http://localhost:11311
  std::string ip;  // the address the node advertises and binds; empty: ROS_IP, else 127.0.0.1
  std::string node_name = "rad";
  int queue_size = 1000;           // messages a slow subscriber may fall behind, per topic
  double master_timeout_s = 10.0;  // waiting for the master at start [s]
};

// What another node sent, in arrival order.
struct Incoming {
  enum class Kind { kSay, kRequest, kSnagRecovery } kind = Kind::kSay;
  std::string text;  // kSay: the person's words; kRequest: the request's name
};

class LiveNode {
 public:
  // @throws std::runtime_error when no master answers within options.master_timeout_s, or when
  // the node name is not a valid ROS name.
  LiveNode(const NodeOptions& options, const PandaKinematics& kinematics,
           const ForceMonitorConfig& bands);
  ~LiveNode();
  LiveNode(const LiveNode&) = delete;
  LiveNode& operator=(const LiveNode&) = delete;

  // Publishes what `record` gained since the last call: samples, events, chat lines.
  void Publish(const scenarios::TrialRecord& record);
  // What arrived since the last call.
  std::vector<Incoming> Poll();
  // False once roscpp shut down (rosnode kill, or the master asked it to).
  [[nodiscard]] bool Ok() const;
  // The fewest subscribers any published topic has: a recorder is connected once this is >= 1.
  [[nodiscard]] int MinSubscribers() const;
  [[nodiscard]] std::string MasterUri() const;
  // False once a parameter could not be set (the master is gone).
  [[nodiscard]] bool ParamsOk() const { return params_ok_; }

 private:
  std::unique_ptr<detail::Link> link_;
  const PandaKinematics& kinematics_;
  double stamp_offset_s_ = 0.0;  // [s] wall-clock time at the start
  std::size_t samples_ = 0, events_ = 0, chat_ = 0;
  bool params_ok_ = true;
};

}  // namespace rad::ros
