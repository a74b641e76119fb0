// rad's records in the plain types of the ROS side (bag_writer.h), for the bag and the node.
#pragma once

#include "bag_writer.h"
#include "rad/controller/events.h"
#include "rad/controller/kinematics.h"
#include "rad/scenarios/writers.h"

namespace rad::ros::detail {

// The body regions, for /rad/person_force/<region>.
BagLayout Layout();
// `kinematics` gives the robot's TF chain from the sample's joint angles.
BagSample ToBagSample(const scenarios::TimeSample& s, const PandaKinematics& kinematics);
// An event for /rad/events, as a line of events.jsonl.
BagText EventText(const Event& e);
// A line of the conversation for /rad/chat: JSON with time_s, speaker and text.
BagText ChatText(const scenarios::ChatLine& c);

}  // namespace rad::ros::detail
