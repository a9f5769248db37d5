<!-- Replays a bag into obscal_ros_node.
     roslaunch obscal obscal_replay.launch bag:=/path/run.bag local_topic:=/odom global_topic:=/global/pose
     An IMU against a wheel odometry (configuration F, only the odometry's increments are used):
     roslaunch obscal obscal_replay.launch bag:=/path/run.bag imu_topic:=/imu/data imu_against:=local local_topic:=/wheel/odom
     With exit_when_done:=true the launch ends when the bag has been played: the node then writes
     its result file (result_path, relative to $ROS_HOME) and exits. rosbag play queues up to 100000
     messages per topic, so that a node busy with an estimate loses none. docs/ros.md. -->
<launch>
  <arg name="bag" doc="bag to play"/>
  <arg name="local_topic" default="/odom" doc="odometry topic in the bag"/>
  <arg name="imu_topic" default="" doc="sensor_msgs/Imu topic as the body instead of local_topic"/>
  <arg name="imu_against" default="global" doc="with imu_topic: calibrate the IMU against global_topic (global) or against the odometry local_topic (local, only its increments used)"/>
  <arg name="global_topic" default="/global/pose" doc="global pose or position topic in the bag"/>
  <arg name="use_sim_time" default="true" doc="run on the bag's clock (rosbag play &#45;&#45;clock)"/>
  <arg name="rate" default="1.0" doc="playback rate factor"/>
  <arg name="start_delay" default="2.0" doc="seconds between advertising and playing, so that the node has subscribed"/>
  <arg name="params" default="$(find obscal)/launch/obscal_params.yaml" doc="parameter file of the node"/>
  <arg name="extra_params" default="$(find obscal)/launch/obscal_params.yaml" doc="second parameter file, loaded after params (e.g. obscal_gps_params.yaml)"/>
  <arg name="body_frame" default="base_link"/>
  <arg name="sensor_frame" default="sensor"/>
  <arg name="result_path" default="obscal_result.yaml"/>
  <arg name="exit_when_done" default="false" doc="shut everything down when the bag has been played"/>
  <arg name="node_name" default="obscal"/>

  <param name="use_sim_time" value="$(arg use_sim_time)"/>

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

  <node pkg="rosbag" type="play" name="player" required="$(arg exit_when_done)"
        args="--clock -q --queue=100000 -r $(arg rate) -d $(arg start_delay) $(arg bag)"/>
</launch>
