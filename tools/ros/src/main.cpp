// obscal_ros_node: live calibration of the extrinsic T_body_sensor and the time offset between a
// local odometry or IMU topic and a global pose or position topic, or an IMU and a local odometry
// or a camera seeing a calibration target, gated by observability (docs/ros.md).
//
// Exit codes (docs/ros.md, as every obscal tool): 0 every parameter trusted at shutdown; 3 finished, but some
// parameter is unobservable or untrusted (or no estimate could be formed); 2 bad parameters or an
// unsupported topic type; 1 the result file could not be written.
#include "obscal/io/guarded_main.h"
#include <csignal>
#include <cstring>
#include <iostream>

#include <ros/callback_queue.h>
#include <ros/ros.h>

#include "calibration_node.h"
#include "node_parameters.h"
#include "obscal/core/errors.h"

namespace {

constexpr int kExitTrusted = 0;
constexpr int kExitWriteFailure = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitUntrusted = 3;

// SIGINT (roslaunch, Ctrl-C) and SIGTERM (process managers) both end the spin, so that the result
// file is written either way. The handler only sets a flag: ros::requestShutdown would make roscpp
// shut down and clear the callback queue, losing the messages received but not yet handled; the
// node drains them first and roscpp shuts down after (on return from main).
volatile std::sig_atomic_t g_stop = 0;
extern "C" void onSignal(int) { g_stop = 1; }

bool wantsHelp(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) return true;
  }
  return false;
}

}  // namespace

static int runTool(int argc, char** argv) {
  if (wantsHelp(argc, argv)) {
    std::cout << "obscal_ros_node: calibrate T_body_sensor and the time offset between a body stream, ~local_topic\n"
                 "(odometry) or ~imu_topic (sensor_msgs/Imu), and ~global_topic (poses or positions), or between\n"
                 "~imu_topic and ~local_topic (the IMU against that odometry's increments; no ~global_topic), or\n"
                 "between ~imu_topic and ~image_topic (a camera seeing a Kalibr ~target, intrinsics from ~camchain), live;\n"
                 "publishes ~result (JSON), /diagnostics and the trusted extrinsic on /tf_static; writes ~result_path\n"
                 "on shutdown. Parameters: docs/ros.md.\n"
                 "Examples: obscal_ros_node _local_topic:=/odom _global_topic:=/global/pose\n"
                 "          obscal_ros_node _imu_topic:=/imu/data _local_topic:=/wheel/odom   (IMU vs wheel odometry)\n"
                 "          obscal_ros_node _imu_topic:=/imu0 _image_topic:=/cam0/image_raw _target:=target.yaml\n"
                 "                          _camchain:=camchain.yaml _camchain_out:=camchain-imucam.yaml   (camera vs IMU)\n"
                 "Exit codes: 0 trusted, 3 some parameter untrusted, 2 bad parameters, 1 result not written.\n"
                 "Calibration parameters (obscal_calibrate's options with underscores; unset: the default shown):\n"
              << obscal::ros_node::calibrationParameterHelp();
    return kExitTrusted;
  }
  ros::init(argc, argv, "obscal", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  ros::NodeHandle nh;
  ros::NodeHandle private_nh("~");

  std::unique_ptr<obscal::ros_node::CalibrationNode> node;
  try {
    std::vector<std::string> unknown;
    obscal::ros_node::NodeParameters parameters = obscal::ros_node::readParameters(private_nh, unknown);
    for (const std::string& name : unknown) ROS_WARN("obscal_ros_node: unknown parameter ~%s ignored", name.c_str());
    node = std::make_unique<obscal::ros_node::CalibrationNode>(nh, private_nh, std::move(parameters));
  } catch (const obscal::InvalidArgument& e) {
    ROS_FATAL("obscal_ros_node: %s", e.what());
    return kExitBadInput;
  }

  ros::CallbackQueue& queue = *ros::getGlobalCallbackQueue();
  while (ros::ok() && !g_stop) queue.callAvailable(ros::WallDuration(0.1));
  if (node->configurationFailed()) return kExitBadInput;
  const std::size_t drained = node->drain();
  if (drained > 0) ROS_INFO("obscal_ros_node: %zu input messages handled after the stop request", drained);
  try {
    const obscal::CalibrationEstimate estimate = node->finish();
    return estimate.valid && estimate.allTrusted() ? kExitTrusted : kExitUntrusted;
  } catch (const obscal::Error& e) {
    std::cerr << "obscal_ros_node: " << e.what() << "\n";
    return kExitWriteFailure;
  }
}

int main(int argc, char** argv) {
  return obscal::io::guardedMain("obscal_ros_node", [&] { return runTool(argc, argv); });
}
