<launch>
  <!-- Phase 2 in the simulator: the robot kidnapped to a start pose in a labyrinth whose map and
       tokens phase 1 saved; navigation (map_server, amcl, move_base), pose transformer, pathfinder, scheduler, inspector. -->
  <arg name="world" default="lab" doc="Simulator world (see labyrinth_sim simulation.launch); a map_server map makes map = sim_world"/>
  <arg name="map_file" doc="map_server YAML of the known labyrinth (phase 1's saved-map.yaml)"/>
  <arg name="token_file" doc="A COPY of phase 1's token_positions.json: the scheduler writes the found flags into it"/>
  <arg name="teleport" default="true" doc="Move the robot to (start_x, start_y, start_yaw) first (false: the world's start pose)"/>
  <arg name="start_x" default="0.0" doc="Start x in the sim_world frame (m)"/>
  <arg name="start_y" default="0.0" doc="Start y in the sim_world frame (m)"/>
  <arg name="start_yaw" default="0.0" doc="Start yaw in the sim_world frame (rad)"/>
  <arg name="strategy" default="shortest_tour" doc="Scheduler strategy: shortest_tour or the seed's nearest"/>
  <arg name="speed" default="5" doc="Simulation speed, multiple of real time (0: as fast as possible)"/>
  <arg name="seed" default="0" doc="Seed of the simulator's noise"/>
  <arg name="faults" default="[]" doc="Faults the simulator injects, a YAML list (see labyrinth_sim simulation.launch)"/>
  <arg name="open_rviz" default="false" doc="Open rviz with the phase 2 view"/>
  <arg name="debug" default="false" doc="Show the inspector's debug messages"/>
  <arg name="shutdown_when_finished" default="true" doc="End the launch once the inspector printed Finished"/>

  <include file="$(find labyrinth_sim)/launch/simulation.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="speed" value="$(arg speed)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="faults" value="$(arg faults)"/>
  </include>
  <node if="$(arg teleport)" pkg="labyrinth_sim" type="sim_teleport" name="sim_teleport">
    <param name="x" value="$(arg start_x)"/>
    <param name="y" value="$(arg start_y)"/>
    <param name="yaw" value="$(arg start_yaw)"/>
  </node>
  <include file="$(find token_inspector)/launch/custom_navigation.launch">
    <arg name="map_file" value="$(arg map_file)"/>
    <arg name="open_rviz" value="$(arg open_rviz)"/>
    <arg name="robot_description" value="false"/>
  </include>
  <include file="$(find current_pos)/launch/launch_transformer.launch">
    <arg name="debug" value="false"/>
  </include>
  <include file="$(find token_inspector)/launch/find_path.launch">
    <arg name="token_file" value="$(arg token_file)"/>
  </include>
  <include file="$(find token_inspector)/launch/scheduler.launch">
    <arg name="token_file" value="$(arg token_file)"/>
    <arg name="strategy" value="$(arg strategy)"/>
  </include>
  <include file="$(find token_inspector)/launch/token_inspector.launch">
    <arg name="debug" value="$(arg debug)"/>
    <arg name="shutdown_when_finished" value="$(arg shutdown_when_finished)"/>
  </include>
</launch>
