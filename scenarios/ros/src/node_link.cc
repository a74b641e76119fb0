#include "node_link.h"

#include <netinet/in.h>
#include <ros/callback_queue.h>
#include <ros/master.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <sys/socket.h>
#include <sys/syscall.h>
#include <unistd.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <map>
#include <stdexcept>
#include <thread>

#include "messages.h"

namespace {

// Set while a node advertises a loopback address (see bind below).
std::atomic<bool> g_loopback_only{false};

bool IsLoopback(const std::string& ip) {
  return ip.rfind("127.", 0) == 0 || ip == "localhost" || ip == "::1";
}

}  // namespace

// roscpp's XML-RPC server (XmlRpc++, the ROS slave API) binds the wildcard address and takes no
// other; roscpp binds its data server to a loopback ROS_IP itself. So that a node on loopback
// listens on loopback only, this definition answers for libc's bind in the process (the
// executable's symbol comes first) and, while g_loopback_only is set, turns a wildcard bind into
// a loopback one. Every other bind goes to the kernel unchanged.
extern "C" int bind(int fd, const sockaddr* addr, socklen_t len) noexcept {
  if (g_loopback_only.load() && addr != nullptr) {
    if (addr->sa_family == AF_INET && len >= sizeof(sockaddr_in)) {
      sockaddr_in in{};
      std::memcpy(&in, addr, sizeof in);
      if (in.sin_addr.s_addr == htonl(INADDR_ANY)) {
        in.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        return static_cast<int>(syscall(SYS_bind, fd, &in, sizeof in));
      }
    } else if (addr->sa_family == AF_INET6 && len >= sizeof(sockaddr_in6)) {
      sockaddr_in6 in6{};
      std::memcpy(&in6, addr, sizeof in6);
      if (IN6_IS_ADDR_UNSPECIFIED(&in6.sin6_addr)) {
        in6.sin6_addr = in6addr_loopback;
        return static_cast<int>(syscall(SYS_bind, fd, &in6, sizeof in6));
      }
    }
  }
  return static_cast<int>(syscall(SYS_bind, fd, addr, len));
}

namespace rad::ros::detail {

struct Link::Impl {
  BagLayout layout;
  double stamp_offset_s = 0.0;
  ::ros::CallbackQueue queue;  // polled by the caller's loop: callbacks run on its thread
  std::unique_ptr<::ros::NodeHandle> handle;
  ::ros::Publisher joints, wrench, keypoints, tf, state;
  std::vector<::ros::Publisher> person;
  std::map<std::string, ::ros::Publisher> texts;
  std::vector<::ros::Subscriber> subscribers;
  std::vector<Incoming> incoming;
  bool params_ok = true;

  bool SetParam(const std::string& name, const XmlRpc::XmlRpcValue& value) {
    if (!params_ok) return false;
    XmlRpc::XmlRpcValue args, result, payload;
    args[0] = ::ros::this_node::getName();
    args[1] = name;
    args[2] = value;
    params_ok = ::ros::master::execute("setParam", args, result, payload, false);
    return params_ok;
  }
};

namespace {

std::string FromEnv(const std::string& given, const char* variable, const std::string& fallback) {
  if (!given.empty()) return given;
  const char* v = std::getenv(variable);
  return v != nullptr && *v != '\0' ? v : fallback;
}

}  // namespace

Link::Link(const LinkOptions& options, const BagLayout& layout) : impl_(std::make_unique<Impl>()) {
  impl_->layout = layout;
  impl_->stamp_offset_s = options.stamp_offset_s;
  ::ros::M_string remappings;
  remappings["__master"] = FromEnv(options.master_uri, "ROS_MASTER_URI", "http://localhost:11311");
  // Loopback unless told otherwise: every server of the node then binds 127.0.0.1 (bind above).
  remappings["__ip"] = FromEnv(options.ip, "ROS_IP", "127.0.0.1");
  g_loopback_only.store(IsLoopback(remappings["__ip"]));
  // rad handles SIGINT itself (first a safe abort, then the emergency stop).
  ::ros::init(remappings, options.node_name, ::ros::init_options::NoSigintHandler);
  // A master that disappears must not hang a call forever (the default retries without end).
  ::ros::master::setRetryTimeout(::ros::WallDuration(1.0));
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration<double>(std::max(0.0, options.master_timeout_s));
  while (!::ros::master::check()) {
    if (std::chrono::steady_clock::now() >= deadline) {
      throw std::runtime_error("no ROS master answers at " + ::ros::master::getURI() +
                               " (start roscore, or give --master or ROS_MASTER_URI)");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  impl_->handle = std::make_unique<::ros::NodeHandle>();
  ::ros::NodeHandle& nh = *impl_->handle;
  nh.setCallbackQueue(&impl_->queue);
  const int q = std::max(1, options.queue_size);
  impl_->joints = nh.advertise<sensor_msgs::JointState>("/joint_states", q);
  impl_->wrench = nh.advertise<geometry_msgs::WrenchStamped>("/rad/wrench_estimate", q);
  for (const std::string& r : layout.regions) {
    impl_->person.push_back(nh.advertise<std_msgs::Float64>("/rad/person_force/" + r, q));
  }
  impl_->keypoints = nh.advertise<geometry_msgs::PoseArray>("/rad/keypoints", q);
  impl_->tf = nh.advertise<tf2_msgs::TFMessage>("/tf", q);
  impl_->state = nh.advertise<std_msgs::String>("/rad/controller_state", q);
  for (const char* topic : {"/rad/events", "/rad/chat", "/rad/robot_says"}) {
    impl_->texts[topic] = nh.advertise<std_msgs::String>(topic, q);
  }
  Impl* impl = impl_.get();
  const auto text = [impl](Incoming::Kind kind) {
    return boost::function<void(const std_msgs::String::ConstPtr&)>(
        [impl, kind](const std_msgs::String::ConstPtr& m) {
          impl->incoming.push_back({kind, m->data});
        });
  };
  impl_->subscribers.push_back(
      nh.subscribe<std_msgs::String>("/rad/person_says", 100, text(Incoming::Kind::kSay)));
  impl_->subscribers.push_back(
      nh.subscribe<std_msgs::String>("/rad/request", 100, text(Incoming::Kind::kRequest)));
  // The paper's Rasa action publishes True here to have the robot resolve a snag itself.
  impl_->subscribers.push_back(nh.subscribe<std_msgs::Bool>(
      "/snag_recovery", 100,
      boost::function<void(const std_msgs::Bool::ConstPtr&)>(
          [impl](const std_msgs::Bool::ConstPtr& m) {
            if (m->data) impl->incoming.push_back({Incoming::Kind::kSnagRecovery, ""});
          })));
}

Link::~Link() {
  impl_->subscribers.clear();
  impl_->handle.reset();
  ::ros::shutdown();
}

void Link::Publish(const BagSample& sample) {
  const SampleMessages m =
      ToMessages(impl_->layout, sample, Stamp(impl_->stamp_offset_s + sample.time_s));
  impl_->joints.publish(m.joints);
  impl_->wrench.publish(m.wrench);
  for (std::size_t r = 0; r < m.person.size() && r < impl_->person.size(); ++r) {
    impl_->person[r].publish(m.person[r]);
  }
  if (m.has_keypoints) impl_->keypoints.publish(m.keypoints);
  impl_->tf.publish(m.tf);
  impl_->state.publish(m.state);
}

void Link::Publish(const BagText& text) {
  const auto it = impl_->texts.find(text.topic);
  if (it == impl_->texts.end()) throw std::logic_error("rad ros: no topic " + text.topic);
  std_msgs::String m;
  m.data = text.json;
  it->second.publish(m);
}

bool Link::SetParam(const std::string& name, const std::string& value) {
  return impl_->SetParam(name, XmlRpc::XmlRpcValue(value));
}
bool Link::SetParam(const std::string& name, double value) {
  return impl_->SetParam(name, XmlRpc::XmlRpcValue(value));
}
bool Link::SetParam(const std::string& name, bool value) {
  return impl_->SetParam(name, XmlRpc::XmlRpcValue(value));
}

std::vector<Incoming> Link::Poll() {
  impl_->queue.callAvailable(::ros::WallDuration(0.0));
  std::vector<Incoming> out;
  out.swap(impl_->incoming);
  return out;
}

bool Link::Ok() const { return ::ros::ok(); }

int Link::MinSubscribers() const {
  int n = static_cast<int>(impl_->joints.getNumSubscribers());
  const auto fewest = [&n](const ::ros::Publisher& p) {
    n = std::min(n, static_cast<int>(p.getNumSubscribers()));
  };
  for (const auto* p : {&impl_->wrench, &impl_->keypoints, &impl_->tf, &impl_->state}) fewest(*p);
  for (const auto& p : impl_->person) fewest(p);
  for (const auto& [topic, p] : impl_->texts) fewest(p);
  return n;
}

std::string Link::MasterUri() const { return ::ros::master::getURI(); }

}  // namespace rad::ros::detail
