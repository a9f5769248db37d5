#include "obscal/io/bag_image_source.h"

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>

#include "obscal/io/image_decoding.h"
#include "obscal/io/input_error.h"
#include "obscal/io/ros_message_as.h"
#include "bag_topics.h"

namespace obscal::io {
namespace {

constexpr const char* kRawImageType = "sensor_msgs/Image";
constexpr const char* kCompressedImageType = "sensor_msgs/CompressedImage";

}  // namespace

struct BagImageSource::Reader {
  std::string bag_path;
  std::string description;  // "bag [topic]"
  bool use_record_time = false;
  bool compressed = false;
  std::unique_ptr<rosbag::Bag> bag;
  std::unique_ptr<rosbag::View> view;
  rosbag::View::iterator it;
  std::size_t count = 0;
  std::size_t index = 0;  // of the last message read, from 1
  std::optional<Timestamp> last_t_ns;

  // rosbag's failures while reading (a chunk that does not decompress) as InputError.
  template <typename Read>
  auto guarded(Read read) -> decltype(read()) {
    try {
      return read();
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      throw InputError(bag_path, 0, std::string("the bag is truncated or corrupted: ") + e.what());
    }
  }

  ImageFrame decode(const rosbag::MessageInstance& m, const std::string& source) const {
    if (compressed) {
      const auto msg = messageAs<sensor_msgs::CompressedImage>(m);
      if (!msg) throw InputError(source, 0, otherDefinition("sensor_msgs/CompressedImage"));
      return {stampOf(msg->header.stamp, m), grayFromEncodedImage(msg->data.data(), msg->data.size(), source), source};
    }
    const auto msg = messageAs<sensor_msgs::Image>(m);
    if (!msg) throw InputError(source, 0, otherDefinition("sensor_msgs/Image"));
    const RawImageView raw{msg->encoding, msg->width, msg->height, msg->step, msg->is_bigendian != 0,
                           msg->data.data(), msg->data.size()};
    return {stampOf(msg->header.stamp, m), grayFromRawImage(raw, source), source};
  }

  Timestamp stampOf(const ros::Time& header_stamp, const rosbag::MessageInstance& m) const {
    return static_cast<Timestamp>(use_record_time ? m.getTime().toNSec() : header_stamp.toNSec());
  }
};

BagImageSource::BagImageSource(const std::string& bag_path, const std::string& topic, bool use_record_time)
    : reader_(std::make_unique<Reader>()) {
  Reader& r = *reader_;
  r.bag_path = bag_path;
  r.description = bag_path + " [" + topic + "]";
  r.use_record_time = use_record_time;
  r.bag = detail::openBag(bag_path);
  const std::string type = detail::checkTopic(bag_path, *r.bag, topic, {kRawImageType, kCompressedImageType}, "image");
  r.compressed = type == kCompressedImageType;
  r.guarded([&] {
    r.view = std::make_unique<rosbag::View>(*r.bag, rosbag::TopicQuery(topic));
    r.count = r.view->size();
    r.it = r.view->begin();
  });
}

BagImageSource::~BagImageSource() = default;

std::size_t BagImageSource::frameCount() const { return reader_->count; }

const std::string& BagImageSource::description() const { return reader_->description; }

std::optional<ImageFrame> BagImageSource::next() {
  Reader& r = *reader_;
  return r.guarded([&]() -> std::optional<ImageFrame> {
    if (r.it == r.view->end()) return std::nullopt;
    ++r.index;
    const std::string source = r.description + " message " + std::to_string(r.index);
    ImageFrame frame = r.decode(*r.it, source);
    ++r.it;
    if (r.last_t_ns && frame.t_ns <= *r.last_t_ns) {
      throw InputError(source, 0,
                       "stamp " + std::to_string(frame.t_ns) + " ns is not after the previous message's (" +
                           std::to_string(r.index - 1) + ", " + std::to_string(*r.last_t_ns) +
                           " ns): the images must be in time order, one per stamp");
    }
    r.last_t_ns = frame.t_ns;
    return frame;
  });
}

}  // namespace obscal::io
