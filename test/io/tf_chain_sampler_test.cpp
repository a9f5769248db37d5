// TfChainSampler: poses of a frame pair from a live TFMessage stream, joined through a static and
// two dynamic links that arrive in separate messages (no master needed: tf2's BufferCore only).
#include "obscal/io/tf_chain_sampler.h"

#include <gtest/gtest.h>

namespace obscal::io {
namespace {

geometry_msgs::TransformStamped link(const std::string& parent, const std::string& child, double t_s, double x) {
  geometry_msgs::TransformStamped t;
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.header.stamp = ros::Time(t_s);
  t.transform.translation.x = x;
  t.transform.rotation.w = 1.0;
  return t;
}

tf2_msgs::TFMessage message(const geometry_msgs::TransformStamped& t) {
  tf2_msgs::TFMessage m;
  m.transforms.push_back(t);
  return m;
}

TEST(TfChainSamplerTest, JoinsStaticAndDynamicLinks) {
  TfChainSampler sampler("world", "sensor");
  sampler.addStatic(message(link("base", "sensor", 0.0, 0.5)));
  EXPECT_TRUE(sampler.add(message(link("world", "base", 100.0, 1.0))).size() == 1);
  const auto poses = sampler.add(message(link("world", "base", 100.1, 2.0)));
  ASSERT_EQ(poses.size(), 1u);
  EXPECT_EQ(poses[0].first, ros::Time(100.1).toNSec());
  EXPECT_NEAR(poses[0].second.translation().x(), 2.5, 1e-12);
}

TEST(TfChainSamplerTest, WaitsForTheOtherDynamicLinkAndKeepsTimeOrder) {
  TfChainSampler sampler("map", "base");
  // map -> odom at 10.0 and 10.2; odom -> base at 10.0, 10.1, 10.2, sent after map -> odom.
  EXPECT_TRUE(sampler.add(message(link("map", "odom", 10.0, 1.0))).empty());
  EXPECT_TRUE(sampler.add(message(link("map", "odom", 10.2, 1.2))).empty());
  std::vector<std::pair<Timestamp, SE3>> poses;
  for (double t : {10.0, 10.1, 10.2}) {
    for (const auto& p : sampler.add(message(link("odom", "base", t, 0.1)))) poses.push_back(p);
  }
  ASSERT_EQ(poses.size(), 3u);
  for (std::size_t i = 1; i < poses.size(); ++i) EXPECT_GT(poses[i].first, poses[i - 1].first);
  EXPECT_NEAR(poses[1].second.translation().x(), 1.1 + 0.1, 1e-9);  // map -> odom interpolated at 10.1
  EXPECT_EQ(sampler.dropped(), 0u);
}

TEST(TfChainSamplerTest, DropsStampsThatNeverResolve) {
  TfChainSampler sampler("world", "sensor");  // "sensor" never appears
  EXPECT_TRUE(sampler.add(message(link("world", "base", 1.0, 0.0))).empty());
  EXPECT_TRUE(sampler.add(message(link("world", "base", 1.0 + 2.0 * TfChainSampler::kPendingHorizonS, 0.0))).empty());
  EXPECT_EQ(sampler.dropped(), 1u);
}

// The bag reader's use: a whole recording inserted (links out of time order, a frame off the
// chain), then resolved at once.
TEST(TfChainSamplerTest, FinishResolvesAWholeRecordingInTimeOrder) {
  TfChainSampler sampler("map", "base", 100.0);
  sampler.insert(message(link("map", "odom", 20.0, 1.0)));
  sampler.insert(message(link("odom", "base", 20.0, 0.1)));
  sampler.insert(message(link("map", "odom", 10.0, 0.0)));  // recorded late
  sampler.insert(message(link("odom", "base", 10.0, 0.1)));
  sampler.insert(message(link("odom", "wheel", 25.0, 0.3)));  // another frame, after the chain: no sample
  const auto poses = sampler.finish();
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_EQ(poses[0].first, ros::Time(10.0).toNSec());
  EXPECT_NEAR(poses[0].second.translation().x(), 0.1, 1e-12);
  EXPECT_EQ(poses[1].first, ros::Time(20.0).toNSec());
  EXPECT_NEAR(poses[1].second.translation().x(), 1.1, 1e-12);
  EXPECT_EQ(sampler.dropped(), 1u);
}

}  // namespace
}  // namespace obscal::io
