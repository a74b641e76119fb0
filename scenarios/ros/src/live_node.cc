#include "rad/ros/live_node.h"

#include <chrono>
#include <limits>
#include <stdexcept>

#include "convert.h"
#include "node_link.h"

namespace rad::ros {

LiveNode::LiveNode(const NodeOptions& options, const PandaKinematics& kinematics,
                   const ForceMonitorConfig& bands)
    : kinematics_(kinematics) {
  stamp_offset_s_ =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  detail::LinkOptions link;
  link.master_uri = options.master_uri;
  link.ip = options.ip;
  link.node_name = options.node_name;
  link.queue_size = options.queue_size;
  link.master_timeout_s = options.master_timeout_s;
  link.stamp_offset_s = stamp_offset_s_;
  try {
    link_ = std::make_unique<detail::Link>(link, detail::Layout());
  } catch (const std::runtime_error&) {
    throw;
  } catch (const std::exception& e) {  // roscpp's InvalidNameException and the like
    throw std::runtime_error(std::string("cannot start the ROS node: ") + e.what());
  }
  params_ok_ = link_->SetParam("/rad/force_thresholds/potential_snag_n", bands.potential_snag_n) &&
               link_->SetParam("/rad/force_thresholds/hazardous_n", bands.hazardous_n) &&
               link_->SetParam("/rad/snag_detected", false);
}

LiveNode::~LiveNode() = default;

void LiveNode::Publish(const scenarios::TrialRecord& record) {
  // In time order across the three kinds, as a subscriber to all of them would want them.
  std::size_t e = events_, c = chat_;
  const auto texts_until = [&](double t) {
    for (; e < record.events.size() && record.events[e].time_s <= t; ++e) {
      const Event& ev = record.events[e];
      link_->Publish(detail::EventText(ev));
      if (!params_ok_) continue;
      if (const auto* s = ev.As<ev::StateChanged>()) {
        params_ok_ = link_->SetParam("/rad/state", std::string(ToString(s->state)));
      } else if (const auto* b = ev.As<ev::BandCrossed>()) {
        params_ok_ = link_->SetParam("/rad/snag_detected", b->band != ForceBand::kNormal);
      }
    }
    for (; c < record.chat.size() && record.chat[c].time_s <= t; ++c) {
      const scenarios::ChatLine& line = record.chat[c];
      link_->Publish(detail::ChatText(line));
      if (line.speaker == "robot") link_->Publish({line.time_s, "/rad/robot_says", line.text});
    }
  };
  for (; samples_ < record.samples.size(); ++samples_) {
    const scenarios::TimeSample& s = record.samples[samples_];
    texts_until(s.time_s);
    link_->Publish(detail::ToBagSample(s, kinematics_));
  }
  // The rest too: ROS orders nothing across topics, and a text should not wait for a sample.
  texts_until(std::numeric_limits<double>::infinity());
  events_ = e;
  chat_ = c;
}

std::vector<Incoming> LiveNode::Poll() {
  std::vector<Incoming> out;
  for (detail::Incoming& in : link_->Poll()) {
    Incoming x;
    x.kind = in.kind == detail::Incoming::Kind::kSay       ? Incoming::Kind::kSay
             : in.kind == detail::Incoming::Kind::kRequest ? Incoming::Kind::kRequest
                                                           : Incoming::Kind::kSnagRecovery;
    x.text = std::move(in.text);
    out.push_back(std::move(x));
  }
  return out;
}

bool LiveNode::Ok() const { return link_->Ok(); }
int LiveNode::MinSubscribers() const { return link_->MinSubscribers(); }
std::string LiveNode::MasterUri() const { return link_->MasterUri(); }

}  // namespace rad::ros
