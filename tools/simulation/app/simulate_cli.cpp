#include "simulate_cli.h"

#include <cmath>
#include <sstream>
#include <vector>

#include "obscal/cli/shared_options.h"
#include "obscal/core/errors.h"

namespace obscal {
namespace simulation {
namespace {

// Whitespace-separated numbers; throws naming the option when the text is not `count` numbers.
std::vector<double> parseNumbers(const std::string& option, const std::string& text, std::size_t count,
                                 const std::string& layout) {
  std::istringstream in(text);
  std::vector<double> values;
  double value = 0.0;
  while (in >> value) values.push_back(value);
  if (!in.eof() || values.size() != count) {
    throw InvalidArgument(option + ": expected " + std::to_string(count) + " numbers '" + layout + "', got '" + text +
                          "'");
  }
  for (const double v : values) {
    if (!std::isfinite(v)) throw InvalidArgument(option + ": values must be finite, got '" + text + "'");
  }
  return values;
}

Eigen::Vector3d parseVector(const std::string& option, const std::string& text) {
  const std::vector<double> v = parseNumbers(option, text, 3, "x y z");
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

// One number (the same on every axis) or three (per axis), each >= 0.
Eigen::Vector3d parseSigma(const std::string& option, const std::string& text) {
  std::istringstream in(text);
  std::size_t count = 0;
  for (double ignored = 0.0; in >> ignored;) ++count;
  const std::vector<double> v = parseNumbers(option, text, count == 1 ? 1 : 3, "s' or 'sx sy sz");
  const Eigen::Vector3d sigma = v.size() == 1 ? Eigen::Vector3d::Constant(v[0]) : Eigen::Vector3d(v[0], v[1], v[2]);
  if ((sigma.array() < 0.0).any()) throw InvalidArgument(option + ": standard deviations must be >= 0, got '" + text + "'");
  return sigma;
}

Eigen::Vector3d parseAxis(const std::string& option, const std::string& text) {
  const Eigen::Vector3d axis = parseVector(option, text);
  if (axis.norm() < 1e-9) throw InvalidArgument(option + ": the axis must be non-zero, got '" + text + "'");
  return axis;
}

// The quaternion is normalised, so that values typed with a few decimals are accepted.
SE3 parseExtrinsic(const std::string& text) {
  const std::vector<double> v = parseNumbers("--extrinsic", text, 7, "x y z qx qy qz qw");
  const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
  if (q.norm() < 1e-6) throw InvalidArgument("--extrinsic: the quaternion must be non-zero, got '" + text + "'");
  return SE3(SO3::fromQuaternion(q.normalized()), Eigen::Vector3d(v[0], v[1], v[2]));
}

GeodeticOrigin parseOrigin(const std::string& text) {
  const std::vector<double> v = parseNumbers("--gps-origin", text, 3, "latitude_deg longitude_deg altitude_m");
  if (std::abs(v[0]) > 90.0 || std::abs(v[1]) > 180.0) {
    throw InvalidArgument("--gps-origin: latitude must be in [-90, 90] and longitude in [-180, 180], got '" + text +
                          "'");
  }
  return GeodeticOrigin{v[0], v[1], v[2]};
}

const CLI::Validator& kPositive = cli::positiveNumber();

const CLI::Validator kNonNegative(
    [](std::string& text) {
      double value = 0.0;
      return CLI::detail::lexical_cast(text, value) && value >= 0.0 && std::isfinite(value)
                 ? std::string()
                 : "must be a number >= 0, got '" + text + "'";
    },
    "NON-NEGATIVE");

// "WxH": EuRoC cam0's 752 x 480 times a scale (its lens at another resolution, scaledCamera).
SimulatedCamera parseImageSize(const std::string& text) {
  int width = 0, height = 0;
  char x = 0;
  std::istringstream in(text);
  const SimulatedCamera euroc = eurocCam0();
  if (!(in >> width >> x >> height) || x != 'x' || !in.eof() || width < 1 || height < 1 ||
      width * euroc.height != height * euroc.width) {
    throw InvalidArgument("--image-size: expected 'WxH' with the aspect of EuRoC cam0's 752x480 (e.g. 376x240), got '" +
                          text + "'");
  }
  return scaledCamera(euroc, static_cast<double>(width) / euroc.width);
}

CameraImuCommand toCameraImuCommand(const SimulateArguments& a, const Scenario& s, bool bag_available) {
  if (a.folder.empty() && a.camera_bag.empty()) {
    throw InvalidArgument("--camera-imu: give --write-folder DIR, --write-camera-bag FILE, or both");
  }
  if (!a.camera_bag.empty() && !bag_available) {
    throw InvalidArgument("--write-camera-bag: this obscal_simulate was built without ROS");
  }
  CameraImuCommand command;
  CameraImuOptions& o = command.options;
  if (a.camera_motion != "target-wave" && a.camera_motion != "target-wave-one-axis") {
    throw InvalidArgument("--camera-motion: expected target-wave or target-wave-one-axis, got '" + a.camera_motion + "'");
  }
  o.motion.one_axis = a.camera_motion == "target-wave-one-axis";
  o.motion.duration_s = s.motion.duration_s;
  o.motion.start_time_ns = s.motion.start_time_ns;
  if (a.target == "aprilgrid") {
    o.target = kalibrAprilGrid();
  } else if (a.target == "checkerboard") {
    o.target = defaultCheckerboard();
  } else {
    throw InvalidArgument("--target: expected aprilgrid or checkerboard, got '" + a.target + "'");
  }
  o.camera = parseImageSize(a.image_size);
  o.render.supersampling = a.supersampling;
  o.image_rate_hz = a.image_rate_hz;
  o.image_noise_sigma_grey = a.image_noise_grey;
  o.exposure_s = a.exposure_s;
  if (a.extrinsic_given) o.extrinsic.T_bc = s.extrinsic.T_bc;
  o.extrinsic.tau_bc_s = s.extrinsic.tau_bc_s;
  o.imu = s.imu;
  o.seed = s.seed;
  command.topics = {a.image_topic, a.imu_topic};
  if (a.image_topic.empty() || a.imu_topic.empty()) throw InvalidArgument("--image-topic, --imu-topic: must not be empty");
  command.folder = a.folder;
  command.camera_bag = a.camera_bag;
  return command;
}

std::string motionTypeList() {
  std::string list;
  for (const MotionType type : allMotionTypes()) list += "\n  " + motionTypeName(type) + ": " + motionTypeDescription(type);
  return list;
}

}  // namespace

void defineOptions(CLI::App& app, SimulateArguments& a) {
  app.add_option("--motion,-m", a.motion, "motion type:" + motionTypeList())->capture_default_str();
  app.add_option("--duration", a.duration_s, "duration in seconds")->capture_default_str()->check(kPositive);
  app.add_option("--seed", a.seed, "seed of the motion shape and of all noise")->capture_default_str();
  app.add_option("--start-time", a.start_time_s, "body time of the first sample, seconds (Unix epoch)")
      ->capture_default_str()
      ->check(kPositive);
  app.add_option("--rotation-axis", a.rotation_axis, "rotation axis k_rot 'x y z' (world frame)")->capture_default_str();
  app.add_option("--translation-axis", a.translation_axis, "translation axis k_trans 'x y z' (world frame)")
      ->capture_default_str();
  app.add_option("--angle-amplitude", a.angle_amplitude_rad, "amplitude of oscillating angles, rad")
      ->capture_default_str()
      ->check(kPositive);
  app.add_option("--angular-rate", a.angular_rate_rad_s, "mean/constant rotation rate, rad/s")
      ->capture_default_str()
      ->check(kPositive);
  app.add_option("--translation-amplitude", a.translation_amplitude_m, "amplitude of oscillating positions, m")
      ->capture_default_str()
      ->check(kPositive);
  app.add_option("--speed", a.speed_m_s, "speed of the constant-velocity motions, m/s")
      ->capture_default_str()
      ->check(kPositive);
  app.add_option("--acceleration", a.acceleration_m_s2, "acceleration of constant-acceleration, m/s^2")
      ->capture_default_str()
      ->check(kPositive);
  app.add_option("--local-rate", a.local_rate_hz, "local odometry rate, Hz")->capture_default_str()->check(kPositive);
  app.add_option("--global-rate", a.global_rate_hz, "global pose rate, Hz")->capture_default_str()->check(kPositive);
  app.add_option("--gps-rate", a.gps_rate_hz, "global position (GPS) rate, Hz")->capture_default_str()->check(kPositive);
  app.add_option("--imu-rate", a.imu_rate_hz, "IMU rate, Hz")->capture_default_str()->check(kPositive);
  app.add_option("--extrinsic", a.extrinsic,
                 "T_bc, the pose of sensor c in the body frame: 'x y z qx qy qz qw' (Hamilton, normalised); its "
                 "translation is also the GPS lever arm")
      ->capture_default_str()
      ->each([&a](const std::string&) { a.extrinsic_given = true; });
  app.add_option("--time-offset", a.time_offset_s, "tau_bc in seconds: t_body = t_sensor + tau_bc")->capture_default_str();
  // The noise names are the calibrator's (docs/naming.md): --global-*-noise is the global sensor's
  // noise per measurement. --local-*-noise is the odometry's random walk there, not the white noise
  // on each local pose simulated here, hence --local-white-*-noise.
  app.add_option("--local-white-rotation-noise", a.local_rotation_noise,
                 "white rotation noise on each local pose, rad: 's' or 'sx sy sz'")
      ->capture_default_str();
  app.add_option("--local-white-translation-noise", a.local_position_noise,
                 "white position noise on each local pose, m: 's' or 'sx sy sz'")
      ->capture_default_str();
  app.add_option("--global-rotation-noise", a.global_rotation_noise,
                 "global pose rotation noise per measurement, rad: 's' or 'sx sy sz'")
      ->capture_default_str();
  app.add_option("--global-translation-noise", a.global_position_noise,
                 "global pose position noise per measurement, m: 's' or 'sx sy sz'")
      ->capture_default_str();
  app.add_option("--gps-noise", a.gps_noise, "GPS position noise (ENU), m: 's' or 'sx sy sz'")->capture_default_str();
  app.add_option("--imu-gyro-noise-density", a.gyro_noise_density, "rad/s/sqrt(Hz)")
      ->capture_default_str()
      ->check(kNonNegative);
  app.add_option("--imu-gyro-random-walk", a.gyro_random_walk, "rad/s^2/sqrt(Hz)")
      ->capture_default_str()
      ->check(kNonNegative);
  app.add_option("--imu-accel-noise-density", a.accel_noise_density, "m/s^2/sqrt(Hz)")
      ->capture_default_str()
      ->check(kNonNegative);
  app.add_option("--imu-accel-random-walk", a.accel_random_walk, "m/s^3/sqrt(Hz)")
      ->capture_default_str()
      ->check(kNonNegative);
  app.add_option("--imu-gyro-bias", a.gyro_bias, "initial gyro bias 'x y z', rad/s")->capture_default_str();
  app.add_option("--imu-accel-bias", a.accel_bias, "initial accelerometer bias 'x y z', m/s^2")->capture_default_str();
  app.add_option("--gps-origin", a.gps_origin, "WGS84 origin of the ENU world frame: 'lat_deg lon_deg alt_m'")
      ->capture_default_str();
  app.add_option("--output,-o", a.output_directory, "output directory (created if missing)")->capture_default_str();
  // --write-*: --bag names an input bag in the other tools.
  app.add_flag("--write-tum", a.tum,
               "write local_poses.tum (T_ab, body time), global_poses.tum (T_ac, sensor time) and imu0.csv "
               "(EuRoC IMU CSV: t[ns], gyro, specific force; body time)");
  app.add_flag("--write-bag", a.bag, "write simulation.bag (ROS 1: odometry, global pose, NavSatFix, IMU)");
  app.add_flag("--write-truth", a.truth, "write truth.yaml (extrinsic, time offset, motion, rates, noise, seed)");
  const std::string camera = "Camera-IMU recording (--camera-imu)";
  app.add_flag("--camera-imu", a.camera_imu,
               "simulate a camera-IMU calibration recording instead (Kalibr's kalibr_calibrate_imu_camera input): "
               "the rig waved in front of a target, images rendered with EuRoC cam0's radtan lens, IMU with the "
               "--imu-* noise; T_bc = --extrinsic (default: EuRoC cam0's T_imu_cam), tau_bc = --time-offset, "
               "length --duration, --seed")
      ->group(camera);
  app.add_option("--camera-motion", a.camera_motion,
                 "target-wave: rotation about all axes; target-wave-one-axis: rotation about the optical axis only "
                 "(degenerate: no rotation about two axes)")
      ->capture_default_str()
      ->group(camera);
  app.add_option("--target", a.target, "aprilgrid (6x6 tag36h11, tagSize 0.088, tagSpacing 0.3) or checkerboard "
                                       "(7x6 inner corners of 0.06 m)")
      ->capture_default_str()
      ->group(camera);
  app.add_option("--image-size", a.image_size, "WxH, EuRoC cam0's lens scaled to it (e.g. 376x240 for fast runs)")
      ->capture_default_str()
      ->group(camera);
  app.add_option("--supersampling", a.supersampling, "n x n samples per pixel (anti-aliasing; 1 is fastest)")
      ->capture_default_str()
      ->check(CLI::Range(1, 16))
      ->group(camera);
  app.add_option("--image-rate", a.image_rate_hz, "image rate, Hz (camera clock)")
      ->capture_default_str()
      ->check(kPositive)
      ->group(camera);
  app.add_option("--image-noise", a.image_noise_grey, "Gaussian image noise, grey levels (of 255)")
      ->capture_default_str()
      ->check(kNonNegative)
      ->group(camera);
  app.add_option("--exposure", a.exposure_s, "exposure time of the motion blur, s (0: none)")
      ->capture_default_str()
      ->check(kNonNegative)
      ->group(camera);
  app.add_option("--write-folder", a.folder,
                 "write Kalibr's bagcreater folder DIR: cam0/<t_ns>.png, imu0.csv, camchain.yaml (no T_cam_imu), "
                 "target.yaml, imu.yaml, truth.yaml; DIR must not exist or be empty")
      ->group(camera);
  app.add_option("--write-camera-bag", a.camera_bag,
                 "write a ROS 1 bag FILE (sensor_msgs/Image mono8, sensor_msgs/Imu) and beside it "
                 "FILE-stem-camchain.yaml, -target.yaml, -imu.yaml, -truth.yaml")
      ->group(camera);
  app.add_option("--image-topic", a.image_topic, "image topic of the camera bag")->capture_default_str()->group(camera);
  app.add_option("--imu-topic", a.imu_topic, "IMU topic of the camera bag")->capture_default_str()->group(camera);
  app.footer(
      "With none of --write-tum, --write-bag, --write-truth, every output is written (without --camera-imu).\n"
      "Exit codes: 0 success, 1 an output could not be written, 2 bad usage or input.");
}

SimulateCommand toCommand(const SimulateArguments& a, bool bag_available) {
  SimulateCommand command;
  Scenario& s = command.scenario;
  try {
    s.motion_type = parseMotionType(a.motion);
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(std::string("--motion: ") + e.what());
  }
  s.seed = a.seed;
  s.motion.duration_s = a.duration_s;
  s.motion.start_time_ns = fromSeconds(a.start_time_s);
  s.motion.rotation_axis_a = parseAxis("--rotation-axis", a.rotation_axis);
  s.motion.translation_axis_a = parseAxis("--translation-axis", a.translation_axis);
  s.motion.angle_amplitude_rad = a.angle_amplitude_rad;
  s.motion.angular_rate_rad_s = a.angular_rate_rad_s;
  s.motion.translation_amplitude_m = a.translation_amplitude_m;
  s.motion.speed_m_s = a.speed_m_s;
  s.motion.acceleration_m_s2 = a.acceleration_m_s2;
  s.extrinsic.T_bc = parseExtrinsic(a.extrinsic);
  if (!std::isfinite(a.time_offset_s) || std::abs(a.time_offset_s) >= a.duration_s) {
    throw InvalidArgument("--time-offset: must be finite and shorter than --duration in magnitude");
  }
  s.extrinsic.tau_bc_s = a.time_offset_s;
  s.local_pose.rate_hz = a.local_rate_hz;
  s.local_pose.noise = {parseSigma("--local-white-rotation-noise", a.local_rotation_noise),
                        parseSigma("--local-white-translation-noise", a.local_position_noise)};
  s.global_pose.rate_hz = a.global_rate_hz;
  s.global_pose.noise = {parseSigma("--global-rotation-noise", a.global_rotation_noise),
                         parseSigma("--global-translation-noise", a.global_position_noise)};
  s.global_position.rate_hz = a.gps_rate_hz;
  s.global_position.noise_m = parseSigma("--gps-noise", a.gps_noise);
  s.imu.rate_hz = a.imu_rate_hz;
  s.imu.noise = {a.gyro_noise_density,
                 a.gyro_random_walk,
                 a.accel_noise_density,
                 a.accel_random_walk,
                 parseVector("--imu-gyro-bias", a.gyro_bias),
                 parseVector("--imu-accel-bias", a.accel_bias)};
  s.origin = parseOrigin(a.gps_origin);

  if (a.camera_imu) {
    command.camera_imu = toCameraImuCommand(a, s, bag_available);
    return command;
  }
  if (!a.folder.empty() || !a.camera_bag.empty()) {
    throw InvalidArgument(std::string(a.folder.empty() ? "--write-camera-bag" : "--write-folder") +
                          ": needs --camera-imu");
  }
  if (a.bag && !bag_available) throw InvalidArgument("--write-bag: this obscal_simulate was built without ROS");
  const bool all = !a.tum && !a.bag && !a.truth;
  command.output_directory = a.output_directory;
  command.write_tum = all || a.tum;
  command.write_bag = a.bag || (all && bag_available);
  command.write_truth = all || a.truth;
  return command;
}

}  // namespace simulation
}  // namespace obscal
