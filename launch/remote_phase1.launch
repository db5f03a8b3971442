<launch>
  <!-- On the remote PC, phase 1 in one launch: SLAM (gmapping), the pose transformer, rviz
       and token_detector (the seed's steps 5 and 6). Start robot_bringup.launch on the robot first. -->
  <arg name="num_tokens" doc="Number of tokens in the labyrinth (required, at least 1)"/>
  <arg name="skip_roundtrip" default="false" doc="Search for tokens at once, without the mapping round trip"/>
  <arg name="debug" default="false" doc="Show the active behaviour in the console"/>
  <arg name="output_dir" default="$(env HOME)/killerrobot" doc="Where token_positions.json and saved-map.yaml/.pgm are written"/>
  <arg name="open_rviz" default="true" doc="Open rviz with the phase 1 view"/>
  <arg name="search_driver" default="in_process" doc="What drives the search to the camera's sightings: in_process (grid_navigation's navigator in token_detector) or move_base (phase 2's move_base, started beside the SLAM)"/>

  <include file="$(find token_detector)/launch/custom_slam.launch">
    <arg name="open_rviz" value="$(arg open_rviz)"/>
  </include>
  <!-- search_driver move_base: the search drives to the camera's sightings with phase 2's move_base. -->
  <include if="$(eval search_driver == 'move_base')" file="$(find token_inspector)/launch/move_base.launch">
    <arg name="shutdown_costmaps" value="true"/>
  </include>
  <include file="$(find token_detector)/launch/token_detector.launch">
    <arg name="num_tokens" value="$(arg num_tokens)"/>
    <arg name="skip_roundtrip" value="$(arg skip_roundtrip)"/>
    <arg name="debug" value="$(arg debug)"/>
    <arg name="search_driver" value="$(arg search_driver)"/>
    <arg name="output_dir" value="$(arg output_dir)"/>
  </include>
</launch>
