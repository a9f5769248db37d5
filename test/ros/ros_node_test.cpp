// obscal_ros_node end to end, on a real ROS master: the test starts its own roscore on loopback
// (free port, ROS_HOME and ROS_LOG_DIR in a temporary directory), simulates bags with known truth
// (obscal_simulate), plays them with `rosbag play --clock`, runs the node, and checks what it
// publishes (/tf_static, /diagnostics, ~result) and the result file it writes on shutdown.
//
// Tolerances: a trusted extrinsic must be within the trust tolerances the node uses (0.5 deg,
// 2 cm; 3 cm for the GPS lever arm, whose z std is ~6 mm at 2 cm noise) and the pose sensor's
// time offset within 2 ms of the truth. Every wait has a timeout; the processes are stopped by
// process group.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <Eigen/Geometry>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>
#include <yaml-cpp/yaml.h>

#include "child_process.h"
#include "imu_odometry_bag.h"
#include "obscal/io/kalibr_camchain.h"

namespace {

using obscal::test::ChildProcess;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

int freeLoopbackPort() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t n = sizeof(a);
  if (::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof(a)) != 0 || ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &n) != 0) {
    ::close(s);
    return -1;
  }
  ::close(s);
  return ntohs(a.sin_port);
}

bool waitUntil(const std::function<bool()>& condition, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(100ms);
  }
  return true;
}

struct Truth {
  Eigen::Quaterniond q_bc;
  Eigen::Vector3d r_bc;
  double tau_bc_s = 0.0;
};

Truth readTruth(const std::string& path) {
  const YAML::Node y = YAML::LoadFile(path);
  const auto q = y["extrinsic"]["q_body_sensor_xyzw"].as<std::vector<double>>();
  const auto r = y["extrinsic"]["r_body_sensor"].as<std::vector<double>>();
  return {Eigen::Quaterniond(q[3], q[0], q[1], q[2]), Eigen::Vector3d(r[0], r[1], r[2]),
          y["timeshift_sensor_body"].as<double>()};
}

double angleDeg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b) * 180.0 / M_PI;
}

// A result file's quaternion [x, y, z, w] and translation [x, y, z].
Eigen::Quaterniond quaternionOf(const YAML::Node& xyzw) {
  const auto q = xyzw.as<std::vector<double>>();
  return Eigen::Quaterniond(q[3], q[0], q[1], q[2]);
}
Eigen::Vector3d vectorOf(const YAML::Node& xyz) {
  const auto v = xyz.as<std::vector<double>>();
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

// What the node published, as seen by a subscriber in the test process.
class Recorder {
 public:
  void onTfStatic(const tf2_msgs::TFMessage::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& t : m->transforms) transforms_[t.child_frame_id] = t;
  }
  void onDiagnostics(const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& s : m->status) {
      std::map<std::string, std::string> values;
      for (const auto& kv : s.values) values[kv.key] = kv.value;
      values["__level"] = std::to_string(static_cast<int>(s.level));
      values["__message"] = s.message;
      diagnostics_[s.name] = values;
    }
  }
  std::optional<geometry_msgs::TransformStamped> transform(const std::string& child) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = transforms_.find(child);
    if (it == transforms_.end()) return std::nullopt;
    return it->second;
  }
  // The latest key/values of the diagnostic status `name` ("" when never received).
  std::string diagnostic(const std::string& name, const std::string& key) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = diagnostics_.find(name);
    if (it == diagnostics_.end()) return "";
    const auto kv = it->second.find(key);
    return kv == it->second.end() ? "" : kv->second;
  }

 private:
  std::mutex mutex_;
  std::map<std::string, geometry_msgs::TransformStamped> transforms_;
  std::map<std::string, std::map<std::string, std::string>> diagnostics_;
};

class RosNodeTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    char pattern[] = "/tmp/obscal_ros_test_XXXXXX";
    ASSERT_NE(::mkdtemp(pattern), nullptr);
    dir_ = pattern;
    const int port = freeLoopbackPort();
    ASSERT_GT(port, 0);
    master_uri_ = "http://127.0.0.1:" + std::to_string(port);
    // Children inherit this environment. /usr/bin first: ROS' Python tools need the system
    // interpreter's modules, which a pyenv python3 earlier on PATH lacks.
    const char* path = std::getenv("PATH");
    ::setenv("PATH", ("/usr/bin:" + std::string(path ? path : "/bin")).c_str(), 1);
    ::setenv("ROS_MASTER_URI", master_uri_.c_str(), 1);
    ::setenv("ROS_IP", "127.0.0.1", 1);
    ::unsetenv("ROS_HOSTNAME");
    ::setenv("ROS_HOME", dir_.c_str(), 1);
    ::setenv("ROS_LOG_DIR", (dir_ + "/log").c_str(), 1);
    const char* package_path = std::getenv("ROS_PACKAGE_PATH");
    ::setenv("ROS_PACKAGE_PATH",
             (std::string(OBSCAL_ROS_PACKAGE_PARENT) + (package_path ? ":" + std::string(package_path) : "")).c_str(), 1);

    roscore_ = std::make_unique<ChildProcess>(
        std::vector<std::string>{"/usr/bin/roscore", "-p", std::to_string(port)}, dir_ + "/roscore.log");
    simulate("general", "general");
    simulate("planar", "planar");

    ros::M_string remappings{{"__master", master_uri_}, {"__ip", "127.0.0.1"}};
    ros::init(remappings, "obscal_ros_node_test", ros::init_options::NoSigintHandler | ros::init_options::AnonymousName);
    ros::master::setRetryTimeout(ros::WallDuration(5.0));
    ASSERT_TRUE(waitUntil([] { return ros::master::check(); }, 20s)) << "roscore did not start:\n" << roscore_->log();
    // The node runs on the played clock; the test itself measures wall time.
    ros::param::set("/use_sim_time", true);
    nh_ = std::make_unique<ros::NodeHandle>();
    recorder_ = std::make_unique<Recorder>();
    subscribers_.push_back(nh_->subscribe("/tf_static", 100, &Recorder::onTfStatic, recorder_.get()));
    subscribers_.push_back(nh_->subscribe("/diagnostics", 1000, &Recorder::onDiagnostics, recorder_.get()));
    spinner_ = std::make_unique<ros::AsyncSpinner>(1);
    spinner_->start();
  }

  static void TearDownTestSuite() {
    if (spinner_) spinner_->stop();
    subscribers_.clear();
    nh_.reset();
    ros::shutdown();
    if (roscore_) roscore_->stop();
    roscore_.reset();
    if (!dir_.empty() && !std::getenv("OBSCAL_KEEP_TEST_DIR")) fs::remove_all(dir_);
  }

  static void simulate(const std::string& motion, const std::string& name) {
    ChildProcess sim({OBSCAL_SIMULATE_EXE, "--motion", motion, "--duration", "30", "--write-bag", "--write-truth", "-o", dir_ + "/" + name},
                     dir_ + "/simulate_" + name + ".log");
    const auto code = sim.waitFor(60s);
    ASSERT_TRUE(code && *code == 0) << sim.log();
  }

  static std::unique_ptr<ChildProcess> startNode(const std::string& name, const std::vector<std::string>& parameters) {
    std::vector<std::string> argv = {OBSCAL_ROS_NODE_EXE, "__name:=" + name, "_estimate_rate:=2"};
    argv.insert(argv.end(), parameters.begin(), parameters.end());
    return std::make_unique<ChildProcess>(argv, dir_ + "/" + name + ".log");
  }

  // Waits until the node has advertised its ~result topic (it subscribes to its inputs before).
  static bool waitForNode(const std::string& name) {
    return waitUntil(
        [&] {
          ros::master::V_TopicInfo topics;
          if (!ros::master::getTopics(topics)) return false;
          for (const auto& t : topics) {
            if (t.name == "/" + name + "/result") return true;
          }
          return false;
        },
        20s);
  }

  // The player's outgoing queue is as generous as the node's subscriber queues (rosbag's default of
  // 100 drops the oldest messages when the subscriber's process is starved for a moment). It starts
  // once every played topic has a subscriber connected, and 2 s later, so that the other nodes
  // subscribed to the same topic are connected too (a message published before a subscriber's
  // connection exists never reaches it), however slowly a loaded machine sets them up.
  static int play(const std::string& bag, const std::string& rate = "3", const std::vector<std::string>& topics = {}) {
    std::vector<std::string> argv = {"/usr/bin/rosbag", "play", "--clock", "-q", "--queue=100000", "--wait-for-subscribers",
                                     "-d", "2", "-r", rate, bag};
    if (!topics.empty()) argv.push_back("--topics");
    argv.insert(argv.end(), topics.begin(), topics.end());
    ChildProcess player(argv, dir_ + "/rosbag_play.log");
    const auto code = player.waitFor(45s);
    return code ? *code : -1;
  }

  // Messages per topic in a bag, from `rosbag info --yaml`.
  static std::map<std::string, int> topicCounts(const std::string& bag) {
    const std::string log = dir_ + "/rosbag_info.yaml";
    fs::remove(log);
    ChildProcess info({"/usr/bin/rosbag", "info", "--yaml", "--key=topics", bag}, log);
    const auto code = info.waitFor(30s);
    std::map<std::string, int> counts;
    if (!code || *code != 0) return counts;
    for (const YAML::Node& t : YAML::LoadFile(log)) counts[t["topic"].as<std::string>()] = t["messages"].as<int>();
    return counts;
  }

  static std::string dir_, master_uri_;
  static std::unique_ptr<ChildProcess> roscore_;
  static std::unique_ptr<ros::NodeHandle> nh_;
  static std::unique_ptr<Recorder> recorder_;
  static std::vector<ros::Subscriber> subscribers_;
  static std::unique_ptr<ros::AsyncSpinner> spinner_;
};

std::string RosNodeTest::dir_, RosNodeTest::master_uri_;
std::unique_ptr<ChildProcess> RosNodeTest::roscore_;
std::unique_ptr<ros::NodeHandle> RosNodeTest::nh_;
std::unique_ptr<Recorder> RosNodeTest::recorder_;
std::vector<ros::Subscriber> RosNodeTest::subscribers_;
std::unique_ptr<ros::AsyncSpinner> RosNodeTest::spinner_;

// General motion: the pose-sensor node and the GPS node (both fed by one playback) publish their
// trusted extrinsic on /tf_static, close to the truth, say so in /diagnostics, exit 0 on SIGINT
// with a result file of the offline tool's schema; a node given an IMU topic as odometry exits 2.
TEST_F(RosNodeTest, GeneralMotionPublishesTrustedExtrinsic) {
  const Truth truth = readTruth(dir_ + "/general/truth.yaml");
  const std::string pose_result = dir_ + "/general_pose.yaml", gps_result = dir_ + "/general_gps.json";
  auto pose_node = startNode("obscal_pose", {"_local_topic:=/odom", "_global_topic:=/global/pose",
                                             "_body_frame:=base_link", "_sensor_frame:=mocap",
                                             "_result_path:=" + pose_result,
                                             "_report_path:=" + dir_ + "/general_pose.html"});
  auto gps_node = startNode("obscal_gps", {"_local_topic:=/odom", "_global_topic:=/gps/fix", "_sensor_frame:=gps",
                                           "_global_translation_noise:=0.02", "_json:=true",
                                           "_result_path:=" + gps_result});
  // The old spelling of ~estimate_rate still works, with a note.
  auto bad_node = startNode("obscal_bad", {"_local_topic:=/imu", "_global_topic:=/global/pose",
                                           "_estimate_period_s:=0.5", "_result_path:=" + dir_ + "/bad.yaml"});
  ASSERT_TRUE(waitForNode("obscal_pose")) << pose_node->log();
  ASSERT_TRUE(waitForNode("obscal_gps")) << gps_node->log();
  ASSERT_TRUE(waitForNode("obscal_bad")) << bad_node->log();

  ASSERT_EQ(play(dir_ + "/general/simulation.bag"), 0);

  const auto bad_code = bad_node->waitFor(10s);
  ASSERT_TRUE(bad_code.has_value()) << "a node with an unsupported topic type must stop by itself";
  EXPECT_EQ(*bad_code, 2);
  EXPECT_NE(bad_node->log().find("sensor_msgs/Imu"), std::string::npos) << bad_node->log();
  EXPECT_NE(bad_node->log().find("~estimate_period_s is deprecated; use ~estimate_rate"), std::string::npos)
      << bad_node->log();
  EXPECT_FALSE(fs::exists(dir_ + "/bad.yaml"));

  ASSERT_TRUE(waitUntil([&] { return recorder_->transform("mocap") && recorder_->transform("gps"); }, 20s))
      << pose_node->log() << gps_node->log();
  const auto mocap = *recorder_->transform("mocap");
  EXPECT_EQ(mocap.header.frame_id, "base_link");
  const Eigen::Quaterniond q(mocap.transform.rotation.w, mocap.transform.rotation.x, mocap.transform.rotation.y,
                             mocap.transform.rotation.z);
  const Eigen::Vector3d r(mocap.transform.translation.x, mocap.transform.translation.y, mocap.transform.translation.z);
  EXPECT_LT(angleDeg(q, truth.q_bc), 0.5);
  EXPECT_LT((r - truth.r_bc).norm(), 0.02) << r.transpose();

  const auto gps = *recorder_->transform("gps");
  const Eigen::Vector3d lever(gps.transform.translation.x, gps.transform.translation.y, gps.transform.translation.z);
  EXPECT_LT((lever - truth.r_bc).norm(), 0.03) << lever.transpose();
  EXPECT_DOUBLE_EQ(gps.transform.rotation.w, 1.0) << "a position sensor has no rotation estimate: identity";

  ASSERT_TRUE(waitUntil([&] { return recorder_->diagnostic("/obscal_pose: calibration", "all_trusted") == "true"; }, 10s));
  EXPECT_EQ(recorder_->diagnostic("/obscal_pose: calibration", "static_transform"), "published");
  EXPECT_EQ(recorder_->diagnostic("/obscal_pose: extrinsic_translation", "trusted"), "true");
  EXPECT_EQ(recorder_->diagnostic("/obscal_pose: extrinsic_rotation", "verdict"), "observable");
  EXPECT_EQ(recorder_->diagnostic("/obscal_gps: extrinsic_translation", "trusted"), "true");
  EXPECT_EQ(recorder_->diagnostic("/obscal_gps: extrinsic_rotation", "trusted"), "") << "no rotation block for GPS";

  EXPECT_EQ(pose_node->stop(60s), 0) << pose_node->log();
  const YAML::Node pose = YAML::LoadFile(pose_result);
  EXPECT_TRUE(pose["all_trusted"].as<bool>());
  EXPECT_EQ(pose["sensor"].as<std::string>(), "global_pose");
  EXPECT_NEAR(pose["timeshift_sensor_body"].as<double>(), truth.tau_bc_s, 0.002);
  const auto t = pose["T_body_sensor_translation"].as<std::vector<double>>();
  EXPECT_LT((Eigen::Vector3d(t[0], t[1], t[2]) - truth.r_bc).norm(), 0.02);
  EXPECT_EQ(pose["input"]["local"]["type"].as<std::string>(), "nav_msgs/Odometry");
  EXPECT_EQ(pose["input"]["global"]["messages"].as<int>(), 600) << "every global message of the bag arrived";
  // ~report_path: the HTML report at shutdown, with the parameters and counts the node has.
  std::ifstream report_file(dir_ + "/general_pose.html");
  const std::string report((std::istreambuf_iterator<char>(report_file)), std::istreambuf_iterator<char>());
  EXPECT_NE(report.find("<strong>Every parameter is trusted.</strong>"), std::string::npos) << pose_node->log();
  EXPECT_NE(report.find("<tr><th>messages</th><td>600</td></tr>"), std::string::npos);
  EXPECT_NE(report.find("<section id=\"residuals\" class=\"unavailable\">"), std::string::npos);

  // The exit code and the file agree on trust (the GPS time offset's std is close to its tolerance).
  const int gps_code = gps_node->stop(15s);
  const YAML::Node gps_doc = YAML::LoadFile(gps_result);  // JSON is YAML
  EXPECT_EQ(gps_code, gps_doc["all_trusted"].as<bool>() ? 0 : 3) << gps_node->log();
  EXPECT_EQ(gps_doc["sensor"].as<std::string>(), "global_position");
  EXPECT_TRUE(gps_doc["parameters"]["extrinsic_translation"]["trusted"].as<bool>());
  EXPECT_TRUE(gps_doc["input"]["global"]["enu_origin_lat_lon_alt"].IsSequence());
}

// The IMU as the body (~imu_topic, sensor_msgs/Imu; obscal_simulate's EuRoC ADIS16448 noise, whose
// densities ~imu_config gives as a EuRoC sensor.yaml) against the global poses of the same bag: the
// trusted extrinsic on /tf_static and in the result file, within the trust tolerances of the truth.
TEST_F(RosNodeTest, ImuTopicAsTheBodyRecoversTheTruth) {
  const Truth truth = readTruth(dir_ + "/general/truth.yaml");
  const std::string result = dir_ + "/general_imu.yaml", sensor_yaml = dir_ + "/imu0_sensor.yaml";
  std::ofstream(sensor_yaml) << "sensor_type: imu\nrate_hz: 200\ngyroscope_noise_density: 1.6968e-04\n"
                                "gyroscope_random_walk: 1.9393e-05\naccelerometer_noise_density: 2.0e-3\n"
                                "accelerometer_random_walk: 3.0e-3\n";
  auto node = startNode("obscal_imu", {"_imu_topic:=/imu", "_imu_config:=" + sensor_yaml, "_global_topic:=/global/pose",
                                       "_body_frame:=imu", "_sensor_frame:=mocap_from_imu", "_result_path:=" + result});
  ASSERT_TRUE(waitForNode("obscal_imu")) << node->log();
  ASSERT_EQ(play(dir_ + "/general/simulation.bag", "3", {"/imu", "/global/pose"}), 0);
  ASSERT_TRUE(waitUntil([&] { return recorder_->transform("mocap_from_imu").has_value(); }, 20s)) << node->log();
  const auto published = *recorder_->transform("mocap_from_imu");
  EXPECT_EQ(published.header.frame_id, "imu");
  const Eigen::Quaterniond q(published.transform.rotation.w, published.transform.rotation.x,
                             published.transform.rotation.y, published.transform.rotation.z);
  EXPECT_LT(angleDeg(q, truth.q_bc), 0.5);

  EXPECT_EQ(node->stop(60s), 0) << node->log();
  const YAML::Node doc = YAML::LoadFile(result);
  EXPECT_TRUE(doc["all_trusted"].as<bool>());
  const auto t = doc["T_body_sensor_translation"].as<std::vector<double>>();
  EXPECT_LT((Eigen::Vector3d(t[0], t[1], t[2]) - truth.r_bc).norm(), 0.02);
  const auto qr = doc["T_body_sensor_quaternion_xyzw"].as<std::vector<double>>();
  EXPECT_LT(angleDeg(Eigen::Quaterniond(qr[3], qr[0], qr[1], qr[2]), truth.q_bc), 0.5);
  EXPECT_NEAR(doc["timeshift_sensor_body"].as<double>(), truth.tau_bc_s, 0.002);
  EXPECT_EQ(doc["input"]["imu"]["type"].as<std::string>(), "sensor_msgs/Imu");
  EXPECT_EQ(doc["input"]["imu"]["messages"].as<int>(), 6001) << "every IMU message of the bag arrived (30 s, 200 Hz)";
  EXPECT_FALSE(doc["input"]["local"]);
}

// IMU configuration F (~imu_topic with ~local_topic, no ~global_topic): the IMU against a wheel
// odometry whose world is tilted 4 deg against gravity and drifts (1 mrad, 3 mm per sqrt(s)), 40 s of
// general motion (imu_odometry_bag.h). The node recovers T_imu_odometry and the time offset within the
// trust tolerances of the truth, its result file says that only the odometry's increments were used,
// and its final verdict (exit code, every block's trust and verdict) is obscal_calibrate's on the same
// bag, with the same estimate to a tenth of a standard deviation.
// A node given all three topics refuses the contradiction, naming ~global_topic.
TEST_F(RosNodeTest, ImuAgainstWheelOdometryRecoversTheTruthWithTheOfflineVerdict) {
  const obscal::test::ImuOdometryBag bag = obscal::test::imuOdometryBagCase();
  const obscal::test::CalibrationCase& truth = bag.truth;
  const std::string bag_path = dir_ + "/imu_odometry.bag", imu_yaml = dir_ + "/imu_odometry_imu.yaml";
  obscal::test::writeImuOdometryBag(bag_path, bag);
  std::ofstream(imu_yaml) << obscal::test::kalibrImuYaml(truth);
  const std::string rotation_noise = std::to_string(truth.local_rotation_drift_rad_per_sqrt_s);
  const std::string translation_noise = std::to_string(truth.local_position_drift_m_per_sqrt_s);

  auto contradiction = startNode("obscal_three_topics", {"_imu_topic:=" + bag.imu_topic,
                                                         "_local_topic:=" + bag.odometry_topic,
                                                         "_global_topic:=/global/pose"});
  const std::string result = dir_ + "/imu_odometry_node.yaml";
  auto node = startNode("obscal_imu_odom", {"_imu_topic:=" + bag.imu_topic, "_local_topic:=" + bag.odometry_topic,
                                            "_imu_config:=" + imu_yaml, "_local_rotation_noise:=" + rotation_noise,
                                            "_local_translation_noise:=" + translation_noise, "_body_frame:=imu_f",
                                            "_sensor_frame:=wheels", "_result_path:=" + result});
  const auto contradiction_code = contradiction->waitFor(20s);
  ASSERT_TRUE(contradiction_code.has_value()) << contradiction->log();
  EXPECT_EQ(*contradiction_code, 2);
  EXPECT_NE(contradiction->log().find("give no ~global_topic"), std::string::npos) << contradiction->log();

  ASSERT_TRUE(waitForNode("obscal_imu_odom")) << node->log();
  ASSERT_EQ(play(bag_path), 0);
  // The live estimates: until the one on every message, or a published transform.
  const std::string summary = "/obscal_imu_odom: calibration";
  waitUntil([&] { return recorder_->transform("wheels") || recorder_->diagnostic(summary, "global_accepted") == "801"; },
            20s);
  const bool published = recorder_->transform("wheels").has_value();
  const std::string withheld = recorder_->diagnostic(summary, "static_transform_reason");
  std::printf("live: global_accepted %s, static transform %s (%s)\n",
              recorder_->diagnostic(summary, "global_accepted").c_str(),
              recorder_->diagnostic(summary, "static_transform").c_str(), withheld.c_str());
  const int node_code = node->stop(60s);
  ASSERT_TRUE(fs::exists(result)) << node->log();
  const YAML::Node doc = YAML::LoadFile(result);
  ASSERT_TRUE(doc["valid"].as<bool>()) << doc["status"].as<std::string>();
  const Eigen::Quaterniond q = quaternionOf(doc["T_body_sensor_quaternion_xyzw"]);
  const Eigen::Vector3d t = vectorOf(doc["T_body_sensor_translation"]);
  const Eigen::Quaterniond q_true = truth.T_bc.rotation().quaternion();
  const double rotation_error_deg = angleDeg(q, q_true);
  const double translation_error_m = (t - truth.T_bc.translation()).norm();
  const double time_error_s = doc["timeshift_sensor_body"].as<double>() - truth.tau_bc_s;
  std::printf("node: rotation error %.4f deg, translation error %.2f mm, time offset error %.3f ms, exit %d\n",
              rotation_error_deg, 1e3 * translation_error_m, 1e3 * time_error_s, node_code);
  EXPECT_LT(rotation_error_deg, 0.5);
  EXPECT_LT(translation_error_m, 0.02);
  EXPECT_LT(std::abs(time_error_s), 0.002);
  EXPECT_EQ(doc["sensor"].as<std::string>(), "local_odometry");
  EXPECT_EQ(doc["sensor_poses"].as<std::string>().rfind("increments:", 0), 0u);
  EXPECT_TRUE(doc["world"].IsScalar());
  EXPECT_EQ(doc["input"]["imu"]["messages"].as<std::size_t>(), 8001u) << "40 s at 200 Hz";
  EXPECT_EQ(doc["input"]["global"]["topic"].as<std::string>(), bag.odometry_topic);
  EXPECT_EQ(doc["input"]["global"]["type"].as<std::string>(), "nav_msgs/Odometry");
  EXPECT_EQ(doc["input"]["global"]["messages"].as<std::size_t>(), 801u) << "40 s at 20 Hz";
  EXPECT_EQ(doc["calibrator_counts"]["global_accepted"].as<std::size_t>(), 801u);
  const bool extrinsic_trusted = doc["parameters"]["extrinsic_rotation"]["trusted"].as<bool>() &&
                                 doc["parameters"]["extrinsic_translation"]["trusted"].as<bool>();
  EXPECT_TRUE(extrinsic_trusted) << node->log();
  // Live, the node publishes only what its live estimate trusts; that estimate reuses the split-half
  // check of three quarters of the data (ConsistencyRefresh::kIfStale), which on this recording
  // rejects the extrinsic (configuration F's sigmas are optimistic on short recordings,
  // docs/calibrator.md), so the transform may be withheld; whatever is published is the truth.
  const std::string expected_state = published ? "published" : "withheld";
  EXPECT_TRUE(waitUntil([&] { return recorder_->diagnostic(summary, "static_transform") == expected_state; },
                        5s))  // the diagnostics follow the transform
      << recorder_->diagnostic(summary, "static_transform");
  if (published) {
    const auto transform = *recorder_->transform("wheels");
    EXPECT_EQ(transform.header.frame_id, "imu_f");
    const auto& r = transform.transform.rotation;
    EXPECT_LT(angleDeg(Eigen::Quaterniond(r.w, r.x, r.y, r.z), q_true), 0.5);
  }

  // The offline tool on the same bag with the same options: one verdict.
  const std::string offline = dir_ + "/imu_odometry_offline.yaml";
  ChildProcess calibrate({OBSCAL_CALIBRATE_EXE, "--bag", bag_path, "--imu-topic", bag.imu_topic, "--local-topic",
                          bag.odometry_topic, "--imu-config", imu_yaml, "--local-rotation-noise", rotation_noise,
                          "--local-translation-noise", translation_noise, "-q", "-o", offline},
                         dir_ + "/calibrate_imu_odometry.log");
  const auto offline_code = calibrate.waitFor(120s);
  ASSERT_TRUE(offline_code.has_value()) << calibrate.log();
  EXPECT_EQ(node_code, *offline_code) << calibrate.log();
  const YAML::Node off = YAML::LoadFile(offline);
  EXPECT_EQ(doc["all_trusted"].as<bool>(), off["all_trusted"].as<bool>());
  EXPECT_EQ(off["sensor"].as<std::string>(), "local_odometry");
  // Same trust, same verdict, and the same estimate to within half its standard deviation: the node
  // estimates as data arrive, the offline tool once, and how many intermediate solves the node
  // fits in depends on the machine's load; they move the points at which the window's oldest
  // keyframes are marginalised (measured 2e-6 to 0.16 sigma apart).
  std::map<std::string, double> difference;
  difference["extrinsic_rotation"] =
      M_PI / 180.0 * angleDeg(q, quaternionOf(off["T_body_sensor_quaternion_xyzw"]));
  difference["extrinsic_translation"] = (t - vectorOf(off["T_body_sensor_translation"])).norm();
  difference["time_offset"] =
      std::abs(doc["timeshift_sensor_body"].as<double>() - off["timeshift_sensor_body"].as<double>());
  for (const auto& [block, d] : difference) {
    const YAML::Node n = doc["parameters"][block], o = off["parameters"][block];
    EXPECT_EQ(n["trusted"].as<bool>(), o["trusted"].as<bool>()) << block << ": node " << n["reason"].as<std::string>()
                                                                << "; offline " << o["reason"].as<std::string>();
    EXPECT_EQ(n["verdict"].as<std::string>(), o["verdict"].as<std::string>()) << block;
    const auto stddev = o["stddev"].as<std::vector<double>>();
    const double smallest = *std::min_element(stddev.begin(), stddev.end());
    EXPECT_LT(d, 0.5 * smallest) << block;
    std::printf("%s: node and offline %s, %s; difference %.3g sigma\n", block.c_str(),
                n["trusted"].as<bool>() ? "trusted" : "untrusted", n["verdict"].as<std::string>().c_str(),
                d / smallest);
  }
}

// SIGINT the moment the test itself receives the last global message, with the bag played at 10x and
// estimates back to back (every 0.05 s while data arrive), so that messages queue behind them; the
// player still sends the last odometry messages after it. The node handles every message it has
// received and still receives from the open connection before its final estimate, and its result
// counts all of them (they were lost when roscpp's shutdown cleared the callback queue).
TEST_F(RosNodeTest, StopRightAfterTheLastMessageCountsEveryMessage) {
  const std::string bag = dir_ + "/general/simulation.bag";
  const std::map<std::string, int> in_bag = topicCounts(bag);
  ASSERT_EQ(in_bag.count("/odom"), 1u);
  ASSERT_EQ(in_bag.count("/global/pose"), 1u);
  const std::string result = dir_ + "/stop_right_after.yaml";
  auto node = startNode("obscal_stop", {"_local_topic:=/odom", "_global_topic:=/global/pose",
                                        "_sensor_frame:=mocap_stop", "_estimate_period_s:=0.05",
                                        "_result_path:=" + result});
  ASSERT_TRUE(waitForNode("obscal_stop")) << node->log();
  const int global_count = in_bag.at("/global/pose");
  std::atomic<int> globals_seen{0};
  const ChildProcess* target = node.get();
  ros::Subscriber last_global = nh_->subscribe<geometry_msgs::PoseStamped>(
      "/global/pose", 1000, [&globals_seen, global_count, target](const geometry_msgs::PoseStamped::ConstPtr&) {
        if (++globals_seen == global_count) target->interrupt();
      });
  ASSERT_EQ(play(bag, "10", {"/odom", "/global/pose"}), 0);
  last_global.shutdown();
  EXPECT_EQ(globals_seen.load(), global_count) << "the test's own subscriber missed a message";
  const int code = node->stop(60s);

  ASSERT_TRUE(fs::exists(result)) << node->log();
  const YAML::Node doc = YAML::LoadFile(result);
  EXPECT_EQ(doc["input"]["local"]["messages"].as<int>(), in_bag.at("/odom")) << node->log();
  EXPECT_EQ(doc["input"]["global"]["messages"].as<int>(), in_bag.at("/global/pose")) << node->log();
  EXPECT_EQ(doc["input"]["global"]["messages"].as<int>(), 600);
  EXPECT_EQ(doc["calibrator_counts"]["local_accepted"].as<int>(), in_bag.at("/odom"));
  EXPECT_EQ(doc["calibrator_counts"]["global_accepted"].as<int>(), 600);
  EXPECT_EQ(code, doc["all_trusted"].as<bool>() ? 0 : 3) << node->log();
  EXPECT_TRUE(doc["all_trusted"].as<bool>()) << node->log();
}

// Planar motion, through the replay launch file: the translation along the rotation axis is
// unobservable, so the node never publishes a static transform, and its diagnostics and result
// file say that the translation is untrusted and why.
TEST_F(RosNodeTest, PlanarMotionWithholdsTheStaticTransform) {
  const std::string result = dir_ + "/planar.yaml";
  ChildProcess launch({"/usr/bin/roslaunch", "obscal", "obscal_replay.launch", "bag:=" + dir_ + "/planar/simulation.bag",
                       "rate:=3", "start_delay:=1", "exit_when_done:=true", "node_name:=obscal_planar",
                       "sensor_frame:=mocap_planar", "result_path:=" + result},
                      dir_ + "/roslaunch_planar.log");
  // The absence of a transform below means something only once the node's /tf_static publisher
  // is connected to the test's subscriber.
  EXPECT_TRUE(waitUntil([] { return subscribers_[0].getNumPublishers() > 0; }, 20s)) << launch.log();
  const auto code = launch.waitFor(60s);
  ASSERT_TRUE(code.has_value()) << launch.log();
  EXPECT_EQ(*code, 0) << launch.log();

  EXPECT_FALSE(recorder_->transform("mocap_planar").has_value()) << "an untrusted extrinsic was published";
  const std::string node = "/obscal_planar";
  EXPECT_EQ(recorder_->diagnostic(node + ": calibration", "static_transform"), "withheld");
  EXPECT_NE(recorder_->diagnostic(node + ": calibration", "static_transform_reason").find("extrinsic_translation untrusted"),
            std::string::npos);
  EXPECT_EQ(recorder_->diagnostic(node + ": extrinsic_translation", "trusted"), "false");
  EXPECT_EQ(recorder_->diagnostic(node + ": extrinsic_translation", "verdict"), "unobservable");
  EXPECT_NE(recorder_->diagnostic(node + ": extrinsic_translation", "std").find("inf"), std::string::npos);

  ASSERT_TRUE(fs::exists(result)) << launch.log();
  const YAML::Node doc = YAML::LoadFile(result);
  EXPECT_FALSE(doc["all_trusted"].as<bool>());
  EXPECT_FALSE(doc["parameters"]["extrinsic_translation"]["trusted"].as<bool>());
  EXPECT_EQ(doc["parameters"]["extrinsic_translation"]["verdict"].as<std::string>(), "unobservable");
  EXPECT_FALSE(doc["parameters"]["extrinsic_translation"]["reason"].as<std::string>().empty());
}

// A camera against a calibration target (~image_topic with ~imu_topic, issue 14): a simulated camera-IMU
// bag (obscal_simulate --camera-imu: 20 s, 20 Hz 376x240 images rendered with 2x2 supersampling, EuRoC
// cam0's lens scaled, its T_imu_cam, a 5 ms time shift, the AprilGrid), played in real time. Detection
// runs off the callbacks and may drop images when it falls behind: the test asserts that every image
// is accounted for (with the target, without it, or dropped) rather than that none is dropped, and
// prints the counts. The node publishes the trusted T_imu_cam on /tf_static, recovers it and the time
// shift within the trust tolerances (0.5 deg, 2 cm, 2 ms), says so in the result file and writes a
// camchain-imucam that reads back with the input's intrinsics. Two nodes refuse their configuration:
// a camchain for another resolution (at the first image, naming the camchain) and ~image_topic with
// ~global_topic (at start, naming ~global_topic).
TEST_F(RosNodeTest, CameraAgainstATargetRecoversTheCameraImuCalibration) {
  const std::string rec = dir_ + "/camera";
  ChildProcess sim({OBSCAL_SIMULATE_EXE, "--camera-imu", "--duration", "20", "--image-size", "376x240",
                    "--supersampling", "2", "--write-camera-bag", rec + ".bag"},
                   dir_ + "/simulate_camera.log");
  const auto sim_code = sim.waitFor(60s);
  ASSERT_TRUE(sim_code && *sim_code == 0) << sim.log();
  const YAML::Node truth = YAML::LoadFile(rec + "-truth.yaml");
  const Eigen::Quaterniond q_true = quaternionOf(truth["q_imu_cam_xyzw"]);
  const Eigen::Vector3d r_true = vectorOf(truth["r_imu_cam"]);
  const double shift_true = truth["timeshift_cam_imu"].as<double>();

  // The same lens at twice the resolution: a camchain that does not describe these images.
  std::vector<obscal::io::KalibrCamera> wrong = obscal::io::readKalibrCamchain(rec + "-camchain.yaml");
  ASSERT_EQ(wrong.front().width, 376);
  wrong.front().width *= 2;
  wrong.front().height *= 2;
  obscal::io::writeKalibrCamchainImucam(rec + "-camchain-752.yaml", wrong);

  const std::string result = dir_ + "/camera_result.yaml", camchain_out = dir_ + "/camera-camchain-imucam.yaml";
  const std::vector<std::string> camera = {"_imu_topic:=/imu0", "_imu_config:=" + rec + "-imu.yaml",
                                           "_image_topic:=/cam0/image_raw", "_target:=" + rec + "-target.yaml"};
  std::vector<std::string> good = camera;
  good.insert(good.end(), {"_camchain:=" + rec + "-camchain.yaml", "_camchain_out:=" + camchain_out,
                           "_body_frame:=imu0", "_sensor_frame:=cam0", "_result_path:=" + result});
  std::vector<std::string> resized = camera;
  resized.insert(resized.end(),
                 {"_camchain:=" + rec + "-camchain-752.yaml", "_result_path:=" + dir_ + "/resized.yaml"});
  std::vector<std::string> contradiction = good;
  contradiction.push_back("_global_topic:=/global/pose");
  auto node = startNode("obscal_camera", good);
  auto resized_node = startNode("obscal_camera_resized", resized);
  auto contradiction_node = startNode("obscal_camera_contradiction", contradiction);
  ASSERT_TRUE(waitForNode("obscal_camera")) << node->log();
  ASSERT_TRUE(waitForNode("obscal_camera_resized")) << resized_node->log();

  const auto contradiction_code = contradiction_node->waitFor(20s);
  ASSERT_TRUE(contradiction_code.has_value());
  EXPECT_EQ(*contradiction_code, 2);
  EXPECT_NE(contradiction_node->log().find("~global_topic"), std::string::npos) << contradiction_node->log();

  ASSERT_EQ(play(rec + ".bag", "1"), 0);
  const auto resized_code = resized_node->waitFor(10s);
  ASSERT_TRUE(resized_code.has_value()) << "a camchain for another image size must stop the node";
  EXPECT_EQ(*resized_code, 2);
  const std::string size_error = "376x240 pixels, but " + rec + "-camchain-752.yaml (cam0) gives the resolution 752x480";
  EXPECT_NE(resized_node->log().find(size_error), std::string::npos) << resized_node->log();
  EXPECT_FALSE(fs::exists(dir_ + "/resized.yaml"));

  ASSERT_TRUE(waitUntil([&] { return recorder_->transform("cam0").has_value(); }, 20s)) << node->log();
  const auto published = *recorder_->transform("cam0");
  EXPECT_EQ(published.header.frame_id, "imu0");
  const Eigen::Quaterniond q(published.transform.rotation.w, published.transform.rotation.x,
                             published.transform.rotation.y, published.transform.rotation.z);
  EXPECT_LT(angleDeg(q, q_true), 0.5);
  EXPECT_NE(recorder_->diagnostic("/obscal_camera: calibration", "images_received"), "");

  EXPECT_EQ(node->stop(60s), 0) << node->log();
  const YAML::Node doc = YAML::LoadFile(result);
  EXPECT_TRUE(doc["all_trusted"].as<bool>()) << node->log();
  EXPECT_LT(angleDeg(quaternionOf(doc["T_body_sensor_quaternion_xyzw"]), q_true), 0.5);
  EXPECT_LT((vectorOf(doc["T_body_sensor_translation"]) - r_true).norm(), 0.02);
  EXPECT_NEAR(doc["timeshift_sensor_body"].as<double>(), shift_true, 0.002);

  const YAML::Node images = doc["input"]["camera"];
  const int messages = images["messages"].as<int>();
  EXPECT_EQ(messages, topicCounts(rec + ".bag").at("/cam0/image_raw")) << "every image arrived";
  const YAML::Node rejected = images["rejected"];
  const int dropped = rejected["dropped_detection_queue_full"].as<int>();
  EXPECT_EQ(images["detected"].as<int>() + dropped, messages);
  int detected = images["with_target"].as<int>();
  for (const char* reason : {"no_target", "only_foreign_tags", "too_few_corners", "ambiguous_orientation"}) {
    detected += rejected[reason].as<int>();
  }
  EXPECT_EQ(detected, images["detected"].as<int>());
  EXPECT_GE(images["with_target"].as<int>(), messages / 2) << "detection fell far behind the camera";
  // The calibrator takes the images with the target, but for the few whose camera pose it cannot find.
  EXPECT_LE(doc["calibrator_counts"]["global_accepted"].as<int>(), images["with_target"].as<int>());
  EXPECT_GE(doc["calibrator_counts"]["global_accepted"].as<int>(), 0.9 * images["with_target"].as<int>());
  std::cout << "images: " << messages << " received, " << images["with_target"].as<int>() << " with the target, "
            << dropped << " dropped" << std::endl;

  // The camchain-imucam: the input's camera with T_cam_imu = T_imu_cam^-1 and the time shift.
  const std::vector<obscal::io::KalibrCamera> out = obscal::io::readKalibrCamchain(camchain_out);
  ASSERT_EQ(out.size(), 1u);
  ASSERT_TRUE(out[0].T_cam_imu.has_value());
  const obscal::SE3 T_imu_cam = out[0].T_cam_imu->inverse();
  const Eigen::Quaterniond q_out = T_imu_cam.rotation().quaternion();
  EXPECT_LT(angleDeg(q_out, q_true), 0.5);
  EXPECT_LT((T_imu_cam.translation() - r_true).norm(), 0.02);
  ASSERT_TRUE(out[0].timeshift_cam_imu_s.has_value());
  EXPECT_NEAR(*out[0].timeshift_cam_imu_s, shift_true, 0.002);
  EXPECT_EQ(out[0].rostopic.value_or(""), "/cam0/image_raw");
  const YAML::Node in_yaml = YAML::LoadFile(rec + "-camchain.yaml")["cam0"];
  const YAML::Node out_yaml = YAML::LoadFile(camchain_out)["cam0"];
  for (const char* key : {"intrinsics", "distortion_coeffs", "resolution"}) {
    EXPECT_EQ(out_yaml[key].as<std::vector<double>>(), in_yaml[key].as<std::vector<double>>()) << key;
  }
}

}  // namespace
