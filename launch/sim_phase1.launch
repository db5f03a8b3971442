<launch>
  <!-- Phase 1 in the simulator: robot, SLAM (gmapping), pose transformer, token_detector (and move_base with search_driver:=move_base). -->
  <arg name="world" default="lab" doc="Simulator world (see labyrinth_sim simulation.launch)"/>
  <arg name="num_tokens" doc="Tokens to find (the world's token count)"/>
  <arg name="output_dir" doc="Where the map and token_positions.json are written"/>
  <arg name="speed" default="5" doc="Simulation speed, multiple of real time (0: as fast as possible)"/>
  <arg name="seed" default="0" doc="Seed of the simulator's noise"/>
  <arg name="faults" default="[]" doc="Faults the simulator injects, a YAML list (see labyrinth_sim simulation.launch)"/>
  <arg name="open_rviz" default="false" doc="Open rviz with the phase 1 view"/>
  <arg name="skip_roundtrip" default="false" doc="Search for tokens at once, without the mapping round trip"/>
  <arg name="debug" default="false" doc="Log token_detector's active behaviour as it changes"/>
  <arg name="search_driver" default="in_process" doc="What drives the search to the camera's sightings: in_process (grid_navigation's navigator in token_detector) or move_base (phase 2's move_base, started beside the SLAM)"/>

  <include file="$(find labyrinth_sim)/launch/simulation.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="speed" value="$(arg speed)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="faults" value="$(arg faults)"/>
  </include>
  <include file="$(find token_detector)/launch/custom_slam.launch">
    <arg name="robot_description" value="false"/>
    <arg name="open_rviz" value="$(arg open_rviz)"/>
  </include>
  <!-- search_driver move_base: the search drives to the camera's sightings with phase 2's move_base. -->
  <include if="$(eval search_driver == 'move_base')" file="$(find token_inspector)/launch/move_base.launch">
    <arg name="shutdown_costmaps" value="true"/>
  </include>
  <include file="$(find token_detector)/launch/token_detector.launch">
    <arg name="num_tokens" value="$(arg num_tokens)"/>
    <arg name="output_dir" value="$(arg output_dir)"/>
    <arg name="skip_roundtrip" value="$(arg skip_roundtrip)"/>
    <arg name="debug" value="$(arg debug)"/>
    <arg name="search_driver" value="$(arg search_driver)"/>
    <arg name="shutdown_when_finished" value="true"/>
  </include>
</launch>
