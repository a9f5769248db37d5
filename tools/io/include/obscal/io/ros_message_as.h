// messageAs<M>: a ROS 1 message as its C++ type, or null when it was recorded or published with
// another definition of that type (another md5sum, from another version of its message package).
// rosbag::MessageInstance::instantiate then gives null and topic_tools::ShapeShifter::instantiate
// throws; a reader must refuse such a message with otherDefinition's reason, never dereference it.
// ROS adapter: header-only (each includer uses its own ROS include directories).
#pragma once

#include <string>

#include <ros/exception.h>

namespace obscal::io {

// `message`: rosbag::MessageInstance or topic_tools::ShapeShifter (anything with instantiate<M>()).
template <typename M, typename Message>
auto messageAs(const Message& message) -> decltype(message.template instantiate<M>()) {
  try {
    return message.template instantiate<M>();
  } catch (const ros::Exception&) {
    return nullptr;
  }
}

// The reason a reader gives for a message of `type` that messageAs refused.
inline std::string otherDefinition(const std::string& type) {
  return "recorded with another definition of " + type + " (its md5sum differs from this build's)";
}

}  // namespace obscal::io
