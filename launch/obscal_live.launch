<!-- obscal_ros_node on a live robot: calibrates while you move the robot, publishes ~result,
     /diagnostics and, once trusted, the extrinsic on /tf_static; writes result_path on shutdown
     (Ctrl-C). Move the robot with rotation about at least two axes, or the diagnostics will say
     which parameter the motion cannot determine and what motion would.
     roslaunch obscal obscal_live.launch local_topic:=/odom global_topic:=/mocap/pose sensor_frame:=mocap
     An IMU against a wheel odometry: imu_topic:=/imu/data imu_against:=local local_topic:=/wheel/odom
     For a GPS: global_topic:=/gps/fix extra_params:=/path/to/obscal/launch/obscal_gps_params.yaml
     (an absolute path: roslaunch does not expand $(find) inside a command-line argument). -->
<launch>
  <arg name="local_topic" default="/odom"/>
  <arg name="imu_topic" default="" doc="sensor_msgs/Imu topic as the body instead of local_topic"/>
  <arg name="imu_against" default="global" doc="with imu_topic: calibrate the IMU against global_topic (global) or against the odometry local_topic (local, only its increments used)"/>
  <arg name="global_topic" default="/global/pose"/>
  <arg name="params" default="$(find obscal)/launch/obscal_params.yaml"/>
  <arg name="extra_params" default="$(find obscal)/launch/obscal_params.yaml" doc="loaded after params"/>
  <arg name="body_frame" default="base_link"/>
  <arg name="sensor_frame" default="sensor"/>
  <arg name="result_path" default="obscal_result.yaml" doc="relative to $ROS_HOME"/>
  <arg name="node_name" default="obscal"/>

  <node pkg="obscal" type="obscal_ros_node" name="$(arg node_name)" output="screen">
    <rosparam command="load" file="$(arg params)"/>
    <rosparam command="load" file="$(arg extra_params)"/>
    <!-- Two of the three topics: local + global, imu + global, or imu + local (imu_against:=local). -->
    <param name="local_topic" value="$(arg local_topic)" if="$(eval imu_topic == '' or imu_against == 'local')"/>
    <param name="global_topic" value="$(arg global_topic)" unless="$(eval imu_topic != '' and imu_against == 'local')"/>
    <param name="imu_topic" value="$(arg imu_topic)"/>
    <param name="body_frame" value="$(arg body_frame)"/>
    <param name="sensor_frame" value="$(arg sensor_frame)"/>
    <param name="result_path" value="$(arg result_path)"/>
  </node>
</launch>
