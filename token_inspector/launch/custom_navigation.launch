<launch>
  <!-- Navigation for phase 2: the saved map, localization (amcl) and move_base, plus rviz.
       On the robot's remote PC these are the real packages as turtlebot3_navigation starts
       them; on plain Debian and in the simulator the workspace's stand-ins (stand_ins:=true). -->
  <arg name="map_file" default="$(env HOME)/killerrobot/saved-map.yaml" doc="Location of the map file (map_server YAML) from phase 1"/>
  <arg name="open_rviz" default="true" doc="Open rviz with the phase 2 view"/>
  <arg name="move_forward_only" default="false" doc="Only move forward (the real move_base's DWA planner gets no backward speeds)"/>
  <arg name="stand_ins" default="false" doc="true: map_files, particle_localization and grid_move_base (plain Debian, simulator); false: map_server, amcl and move_base from turtlebot3_navigation, as on the robot's remote PC"/>
  <arg name="model" default="burger" doc="TurtleBot3 model for turtlebot3_navigation's parameters (real packages only)"/>

  <group if="$(arg stand_ins)">
    <include file="$(find map_files)/launch/map_server.launch">
      <arg name="map_file" value="$(arg map_file)"/>
    </include>
    <include file="$(find particle_localization)/launch/amcl.launch"/>
    <include file="$(find grid_move_base)/launch/move_base.launch"/>
  </group>

  <!-- What turtlebot3_navigation.launch starts. Inside this group roslaunch never
       resolves the $(find turtlebot3_...) when stand_ins is true. -->
  <group unless="$(arg stand_ins)">
    <include file="$(find turtlebot3_bringup)/launch/turtlebot3_remote.launch">
      <arg name="model" value="$(arg model)"/>
    </include>
    <node pkg="map_server" type="map_server" name="map_server" args="$(arg map_file)"/>
    <include file="$(find turtlebot3_navigation)/launch/amcl.launch"/>
    <include file="$(find turtlebot3_navigation)/launch/move_base.launch">
      <arg name="model" value="$(arg model)"/>
      <arg name="move_forward_only" value="$(arg move_forward_only)"/>
    </include>
  </group>

  <node if="$(arg open_rviz)" pkg="rviz" type="rviz" name="rviz_phase2"
        args="-d $(find token_inspector)/rviz/phase2.rviz"/>
</launch>
