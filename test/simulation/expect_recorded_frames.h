// The written images of a simulated camera-IMU recording read back, frame by frame, through any
// image source (a bag topic, a Kalibr folder): the same count, stamps and pixels, and nothing more.
#pragma once

#include <optional>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "obscal/io/image_source.h"
#include "obscal/simulation/camera_imu_scenario.h"

inline void expectRecordedFrames(obscal::io::ImageSource& source,
                                 const obscal::simulation::CameraImuRecording& recording) {
  ASSERT_EQ(source.frameCount(), recording.frameCount());
  for (std::size_t i = 0; i < recording.frameCount(); ++i) {
    const std::optional<obscal::io::ImageFrame> frame = source.next();
    ASSERT_TRUE(frame.has_value());
    EXPECT_EQ(frame->t_ns, recording.frameTimes()[i]);
    EXPECT_EQ(cv::norm(frame->image, recording.frame(i).rendered.image, cv::NORM_INF), 0.0) << "frame " << i;
  }
  EXPECT_FALSE(source.next().has_value());
}
