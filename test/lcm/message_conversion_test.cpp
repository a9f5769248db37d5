// The IMU message (imu_with_covariance_t) through encode, safeDecode and toImu: every value comes
// back exactly, row-major covariances stay row-major, non-finite values reach the calibrator (which
// counts them), and truncated or foreign datagrams do not decode.
#include "obscal/lcm/message_conversion.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "obscal/core/errors.h"
#include "obscal/lcm/safe_decode.h"

namespace obscal::lcm_bridge {
namespace {

template <typename Message>
std::vector<std::uint8_t> encoded(const Message& m) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

ImuInput reading() {
  ImuInput r;
  r.t_ns = 1700000000123456789;
  r.gyro = Eigen::Vector3d(0.1, -0.25, 1.5e-3);
  r.accel = Eigen::Vector3d(0.3, -0.02, 9.81);
  Eigen::Matrix3d gyro_cov;  // not symmetric: a transposition would show
  gyro_cov << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  r.gyro_covariance = gyro_cov * 1e-8;
  r.accel_covariance = gyro_cov.transpose() * 1e-6;
  return r;
}

ImuInput decodedThroughLcm(const ImuInput& in) {
  const std::vector<std::uint8_t> bytes = encoded(toMessage(in));
  obscal_lcm::imu_with_covariance_t m;
  EXPECT_TRUE(safeDecode(m, bytes.data(), static_cast<int>(bytes.size())));
  return toImu(m);
}

TEST(ImuMessageTest, RoundTripIsExact) {
  const ImuInput in = reading();
  const ImuInput out = decodedThroughLcm(in);
  EXPECT_EQ(out.t_ns, in.t_ns);
  EXPECT_EQ(out.gyro, in.gyro);
  EXPECT_EQ(out.accel, in.accel);
  ASSERT_TRUE(out.gyro_covariance && out.accel_covariance);
  EXPECT_EQ(*out.gyro_covariance, *in.gyro_covariance);
  EXPECT_EQ(*out.accel_covariance, *in.accel_covariance);
  // Row-major on the wire, as the .lcm file says.
  const obscal_lcm::imu_with_covariance_t m = toMessage(in);
  EXPECT_EQ(m.angular_velocity_covariance[1], 2e-8);
  EXPECT_EQ(m.linear_acceleration_covariance[1], 4e-6);
}

TEST(ImuMessageTest, WithoutCovarianceNoneIsRead) {
  ImuInput in = reading();
  in.gyro_covariance.reset();
  in.accel_covariance.reset();
  obscal_lcm::imu_with_covariance_t m = toMessage(in);
  EXPECT_FALSE(m.has_covariance);
  m.angular_velocity_covariance[0] = 5.0;  // garbage in an unused field is ignored
  const ImuInput out = toImu(m);
  EXPECT_FALSE(out.gyro_covariance || out.accel_covariance);
  in.accel_covariance = Eigen::Matrix3d::Identity();
  EXPECT_THROW(toMessage(in), InvalidArgument);  // one covariance without the other
}

TEST(ImuMessageTest, NonFiniteValuesPassThroughForTheCalibratorToCount) {
  obscal_lcm::imu_with_covariance_t m = toMessage(reading());
  m.angular_velocity[2] = std::numeric_limits<double>::quiet_NaN();
  m.linear_acceleration[0] = std::numeric_limits<double>::infinity();
  const ImuInput in = toImu(m);
  EXPECT_TRUE(std::isnan(in.gyro.z()));
  EXPECT_TRUE(std::isinf(in.accel.x()));
  EXPECT_EQ(in.gyro.x(), reading().gyro.x());
}

TEST(ImuMessageTest, TruncatedOrForeignDatagramIsUndecodable) {
  const std::vector<std::uint8_t> bytes = encoded(toMessage(reading()));
  obscal_lcm::imu_with_covariance_t m;
  for (std::size_t size = 0; size < bytes.size(); ++size) {
    EXPECT_FALSE(safeDecode(m, bytes.data(), static_cast<int>(size))) << size;
  }
  // A pose message on the IMU channel: the type hash differs.
  const std::vector<std::uint8_t> pose = encoded(toMessage(1, SE3()));
  EXPECT_FALSE(safeDecode(m, pose.data(), static_cast<int>(pose.size())));
}

}  // namespace
}  // namespace obscal::lcm_bridge
