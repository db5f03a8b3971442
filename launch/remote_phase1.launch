<launch>
  <!-- On the remote PC, phase 1 in one launch: SLAM (gmapping), the pose transformer, rviz
       and token_detector (the seed's steps 5 and 6). Start robot_bringup.launch on the robot first. -->
  <arg name="num_tokens" doc="Number of tokens in the labyrinth (required, at least 1)"/>
  <arg name="skip_roundtrip" default="false" doc="Search for tokens at once, without the mapping round trip"/>
  <arg name="debug" default="false" doc="Show the active behaviour in the console"/>
  <arg name="output_dir" default="$(env HOME)/killerrobot" doc="Where token_positions.json and saved-map.yaml/.pgm are written"/>
  <arg name="open_rviz" default="true" doc="Open rviz with the phase 1 view"/>
  <arg name="stack" default="real" doc="real: gmapping; stand_ins: the workspace's SLAM stand-in"/>

  <include file="$(find token_detector)/launch/custom_slam.launch">
    <arg name="stack" value="$(arg stack)"/>
    <arg name="open_rviz" value="$(arg open_rviz)"/>
  </include>
  <include file="$(find token_detector)/launch/token_detector.launch">
    <arg name="num_tokens" value="$(arg num_tokens)"/>
    <arg name="skip_roundtrip" value="$(arg skip_roundtrip)"/>
    <arg name="debug" value="$(arg debug)"/>
    <arg name="output_dir" value="$(arg output_dir)"/>
  </include>
</launch>
