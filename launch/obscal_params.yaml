# Parameters of obscal_ros_node (private namespace ~), for a global POSE sensor (motion capture,
# a map-based localiser). Names are obscal_calibrate's option names with underscores
# (docs/calibrate.md, docs/naming.md); the node maps them to the calibrator's options with the same
# code. A parameter left unset takes the engine's default, which `obscal_ros_node --help` prints;
# this file sets only what a launch needs, and names the others commented out.
# Load with <rosparam command="load" file="..."/> inside the <node> element. docs/ros.md.

# --- Inputs (the launch files set the topics from their arguments) ---
# local_topic: /odom           # odometry of the body b: nav_msgs/Odometry, geometry_msgs/PoseStamped,
#                              # PoseWithCovarianceStamped, TransformStamped or tf2_msgs/TFMessage
# global_topic: /global/pose   # the sensor c: any pose type above, or sensor_msgs/NavSatFix or
#                              # geometry_msgs/PointStamped (positions: GPS, total station)
# imu_topic: /imu/data         # sensor_msgs/Imu as the body instead of local_topic; with local_topic
#                              # and no global_topic the odometry is the sensor (IMU against wheel
#                              # odometry, configuration F: only its increments are used)
# The type is read from each topic's connection (no type parameter). For a tf2_msgs/TFMessage
# topic (e.g. /tf) name the frame pair whose transform is the pose (parent -> child):
local_parent_frame: ""
local_child_frame: ""
global_parent_frame: ""
global_child_frame: ""
# Stamp messages by their time of receipt (the played clock under use_sim_time) instead of the
# header stamp; for drivers that leave header.stamp empty.
use_record_time: false

# --- Calibration ---
# Prior T_body_sensor [x, y, z, qx, qy, qz, qw] (body <- sensor; default identity). Directions the
# motion leaves unobservable stay at this value, and are reported untrusted.
# initial_extrinsic: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]
# Prior time offset in s, in the sense t_body = t_sensor + offset (unset: 0, or the middle of a
# search range that excludes 0).
# initial_time_offset: <s>
# Range [min, max] in s searched by the initial cross-correlation of rotation rates (speeds for a
# position sensor).
# time_offset_search: [<min s>, <max s>]
# Search [-600, 600] s instead, for clocks that are minutes apart.
# wide_time_offset_search: true
# Start from the priors instead of cross-correlation, hand-eye and least squares.
# no_initialisation: true
# Noise levels: left unset, they are estimated from the data at initialisation (recommended).
# Setting any of them fixes all four (those not set at the engine's defaults).
# Odometry noise as a random walk (it also absorbs slow drift between the streams): rad/sqrt(s), m/sqrt(s).
# local_rotation_noise: <rad/sqrt(s)>
# local_translation_noise: <m/sqrt(s)>
# Global noise in rad and m, used for messages without a usable covariance (PoseStamped,
# TransformStamped, an all-zero covariance).
# global_rotation_noise: <rad>
# global_translation_noise: <m>
# Trust tolerances: a parameter block is trusted (and the extrinsic published on /tf_static) only
# when the motion determines it and every posterior standard deviation is below these.
# rotation_tolerance_deg: <deg>
# translation_tolerance_m: <m>
# time_offset_tolerance_s: <s>
# Sliding-window length in keyframes (one keyframe per global message); older keyframes are
# marginalised, so information accumulates at a bounded cost.
# window: <keyframes>

# --- Outputs ---
# tf frames of the published extrinsic: parent (the body/odometry frame) and child (the sensor).
body_frame: base_link
sensor_frame: sensor
# Broadcast the trusted extrinsic on /tf_static (never before rotation and translation are trusted).
publish_tf: true
# Result file written atomically on shutdown (same schema as obscal_calibrate); a relative path is
# relative to the node's working directory ($ROS_HOME under roslaunch). Empty: obscal_result.yaml.
result_path: ""
# Write the result file as JSON instead of YAML (~result is always JSON).
json: false
# estimate() calls, and ~result and /diagnostics publications, per second of wall-clock time (Hz;
# ~estimate_period_s in s is the deprecated spelling).
# estimate_rate: <Hz>
