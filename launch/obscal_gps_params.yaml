# Parameters of obscal_ros_node for a global POSITION sensor (sensor_msgs/NavSatFix GPS or
# geometry_msgs/PointStamped): only the lever arm (extrinsic translation) and the time offset are
# estimated; the published transform then has identity rotation. Every parameter is explained in
# obscal_params.yaml; only the values that differ from it are set here, so load this file after it.

# GPS noise in m, used when a fix has no usable covariance (position_covariance_type UNKNOWN):
# estimated from the data unless set (setting it fixes every noise level, see obscal_params.yaml).
# global_translation_noise: 0.02
# Speeds are correlated for the initial time offset: keep the search range tight if you can.
time_offset_search: [-2.0, 2.0]
# (the launch files set sensor_frame from their argument, e.g. sensor_frame:=gps)
