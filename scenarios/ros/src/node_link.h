// The ROS side of `rad ros` in plain C++17 types (see bag_writer.h for why): a roscpp node that
// publishes a trial's samples and texts and collects what other nodes send it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "bag_writer.h"

namespace rad::ros::detail {

struct LinkOptions {
  std::string master_uri;  // empty: ROS_MASTER_URI, else http://localhost:11311
  std::string ip;          // the address the node advertises; empty: ROS_IP, else 127.0.0.1
  std::string node_name = "rad";
  int queue_size = 1000;           // messages a slow subscriber may fall behind, per topic
  double master_timeout_s = 10.0;  // waiting for the master at start [s]
  double stamp_offset_s = 0.0;     // added to simulated times for the stamps [s]
};

// What another node sent, in arrival order.
struct Incoming {
  enum class Kind { kSay, kRequest, kSnagRecovery } kind = Kind::kSay;
  std::string text;  // kSay: the person's words; kRequest: a request's name
};

class Link {
 public:
  // Initialises roscpp (once per process) and advertises every topic.
  // @throws std::runtime_error when no master answers within master_timeout_s.
  Link(const LinkOptions& options, const BagLayout& layout);
  ~Link();
  Link(const Link&) = delete;
  Link& operator=(const Link&) = delete;

  void Publish(const BagSample& sample);
  // `topic`: /rad/events, /rad/chat (JSON) or /rad/robot_says (plain text).
  void Publish(const BagText& text);
  // A parameter on the master; false (and no further tries) once the master does not answer.
  bool SetParam(const std::string& name, const std::string& value);
  bool SetParam(const std::string& name, double value);
  bool SetParam(const std::string& name, bool value);
  // Runs the callbacks of what arrived since the last call.
  std::vector<Incoming> Poll();
  // False once roscpp shut down (rosnode kill, the master asked it to).
  [[nodiscard]] bool Ok() const;
  // The fewest subscribers any of the published topics has.
  [[nodiscard]] int MinSubscribers() const;
  [[nodiscard]] std::string MasterUri() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rad::ros::detail
