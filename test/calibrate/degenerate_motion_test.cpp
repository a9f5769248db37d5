// Planar motion (obscal_simulate --motion planar) cannot determine the lever arm along the rotation
// axis: obscal_calibrate must finish with exit code 3, keep that component at its prior, mark the
// translation untrusted and say why, while still recovering what the motion does determine.
// Read through the YAML result, so this also checks the YAML form of the schema.
#include <cmath>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "process_directory.h"
#include "tool_run.h"

namespace obscal::test {
namespace {

TEST(DegenerateMotionTest, PlanarMotionLeavesVerticalLeverArmUntrustedAtThePrior) {
  const std::string dir = processDirectory() + "planar";
  const std::string simulate = std::string(OBSCAL_SIMULATE_EXE) + " --motion planar --duration 30 --seed 3 --write-tum --write-truth -o " + dir;
  ASSERT_EQ(std::system((simulate + " > /dev/null").c_str()), 0);
  const YAML::Node truth = YAML::LoadFile(dir + "/truth.yaml");
  const double z_truth = truth["extrinsic"]["r_body_sensor"][2].as<double>();
  ASSERT_GT(std::abs(z_truth), 0.1) << "the truth must differ from the prior (0) for this test to mean anything";

  const std::string output = dir + "/result.yaml";
  const ToolRun run = runCalibrate("--local " + dir + "/local_poses.tum --global " + dir + "/global_poses.tum -o " + output);
  ASSERT_EQ(run.exit_code, 3) << run.out;
  EXPECT_NE(run.out.find("UNTRUSTED"), std::string::npos) << run.out;

  const YAML::Node result = YAML::LoadFile(output);
  EXPECT_TRUE(result["valid"].as<bool>());
  EXPECT_FALSE(result["all_trusted"].as<bool>());
  const YAML::Node translation = result["parameters"]["extrinsic_translation"];
  EXPECT_FALSE(translation["trusted"].as<bool>());
  EXPECT_EQ(translation["verdict"].as<std::string>(), "unobservable");
  EXPECT_NE(translation["reason"].as<std::string>().find("rotation axis"), std::string::npos);
  EXPECT_FALSE(translation["advice"].as<std::string>().empty());
  ASSERT_EQ(translation["unobservable_directions_body"].size(), 1u);
  EXPECT_NEAR(std::abs(translation["unobservable_directions_body"][0][2].as<double>()), 1.0, 1e-3);
  EXPECT_TRUE(std::isinf(translation["stddev"][2].as<double>()));

  // z stays at the prior (0), far from the truth; x and y are still determined.
  const YAML::Node r = result["T_body_sensor_translation"];
  EXPECT_LT(std::abs(r[2].as<double>()), translation["tolerance"].as<double>());
  for (int axis = 0; axis < 2; ++axis) {
    EXPECT_NEAR(r[axis].as<double>(), truth["extrinsic"]["r_body_sensor"][axis].as<double>(),
                4.0 * translation["stddev"][axis].as<double>());
  }
  EXPECT_TRUE(result["parameters"]["extrinsic_rotation"]["trusted"].as<bool>());
  EXPECT_TRUE(result["parameters"]["time_offset"]["trusted"].as<bool>());
}

}  // namespace
}  // namespace obscal::test
