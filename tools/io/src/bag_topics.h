// Shared by the bag readers (bag_reader.cpp, bag_image_source.cpp): opening a bag and checking a
// topic, rosbag's exceptions turned into InputError naming the bag.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <rosbag/bag.h>

#include "obscal/io/bag_reader.h"

namespace obscal::io::detail {

// Opens a bag for reading after validating its structure (bag_validation.h).
std::unique_ptr<rosbag::Bag> openBag(const std::string& path);

// The bag's topics, sorted by name, with their types and message counts.
std::vector<BagTopicInfo> topicsOf(const std::string& path, rosbag::Bag& bag);

// Checks that `topic` exists with one of `supported` types and has messages; returns its type.
// The errors list the topics present, or the supported types ("a supported <what> type").
std::string checkTopic(const std::string& path, rosbag::Bag& bag, const std::string& topic,
                       const std::vector<std::string>& supported, const char* what);

}  // namespace obscal::io::detail
