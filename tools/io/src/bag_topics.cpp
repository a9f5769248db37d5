#include "bag_topics.h"

#include <algorithm>
#include <sstream>

#include <rosbag/view.h>

#include "obscal/io/bag_validation.h"
#include "obscal/io/input_error.h"
#include "obscal/io/ros_message_sample.h"

namespace obscal::io::detail {

std::unique_ptr<rosbag::Bag> openBag(const std::string& path) {
  validateBagStructure(path);  // librosbag trusts its input: refuse a corrupted file first
  auto bag = std::make_unique<rosbag::Bag>();
  try {
    bag->open(path, rosbag::bagmode::Read);
  } catch (const std::exception& e) {
    throw InputError(path, 0, std::string("cannot open as a ROS 1 bag (missing, unreadable, not a bag, or corrupted): ") + e.what());
  }
  return bag;
}

std::vector<BagTopicInfo> topicsOf(const std::string& path, rosbag::Bag& bag) {
  std::vector<BagTopicInfo> topics;
  try {
    rosbag::View view(bag);
    for (const rosbag::ConnectionInfo* c : view.getConnections()) {
      auto it = std::find_if(topics.begin(), topics.end(), [&](const BagTopicInfo& t) { return t.name == c->topic; });
      if (it == topics.end()) topics.push_back({c->topic, c->datatype, 0});
    }
    for (BagTopicInfo& t : topics) t.messages = rosbag::View(bag, rosbag::TopicQuery(t.name)).size();
  } catch (const std::exception& e) {
    throw InputError(path, 0, std::string("the bag is truncated or corrupted: ") + e.what());
  }
  std::sort(topics.begin(), topics.end(), [](const BagTopicInfo& a, const BagTopicInfo& b) { return a.name < b.name; });
  return topics;
}

std::string checkTopic(const std::string& path, rosbag::Bag& bag, const std::string& topic,
                       const std::vector<std::string>& supported, const char* what) {
  const std::vector<BagTopicInfo> topics = topicsOf(path, bag);
  const auto it = std::find_if(topics.begin(), topics.end(), [&](const BagTopicInfo& t) { return t.name == topic; });
  if (it == topics.end()) {
    std::ostringstream msg;
    msg << "topic '" << topic << "' is not in the bag; topics present:";
    for (const BagTopicInfo& t : topics) msg << "\n  " << t.name << " (" << t.type << ", " << t.messages << " messages)";
    if (topics.empty()) msg << " none";
    throw InputError(path, 0, msg.str());
  }
  if (std::find(supported.begin(), supported.end(), it->type) == supported.end()) {
    throw InputError(path, 0, "topic '" + topic + "' has type " + it->type + ", which is not a supported " + what +
                                  " type (supported: " + typeList(supported) + ")");
  }
  if (it->messages == 0) throw InputError(path, 0, "topic '" + topic + "' has no messages");
  return it->type;
}

}  // namespace obscal::io::detail
