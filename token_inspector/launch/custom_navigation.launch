<launch>
  <!-- Navigation for phase 2: the saved map, localization (amcl) and move_base, plus rviz.
       map_server, and amcl and move_base as turtlebot3_navigation starts them, with this
       package's param/amcl.yaml and param/move_base.yaml over TurtleBot3's parameters
       (robot_navigation.launch; a team starts that once per robot beside one map_server). -->
  <arg name="map_file" default="$(env HOME)/killerrobot/saved-map.yaml" doc="Location of the map file (map_server YAML) from phase 1"/>
  <arg name="robot_description" default="true" doc="Publish the Burger's frames from its URDF (turtlebot3_remote.launch), as on the robot; the simulator publishes its own"/>
  <arg name="model" default="$(optenv TURTLEBOT3_MODEL burger)" doc="TurtleBot3 model for turtlebot3's launch files"/>
  <arg name="open_rviz" default="true" doc="Open rviz with the phase 2 view"/>
  <arg name="move_forward_only" default="false" doc="Only move forward (the real move_base's DWA planner gets no backward speeds)"/>

  <include if="$(arg robot_description)" file="$(find turtlebot3_bringup)/launch/turtlebot3_remote.launch">
    <arg name="model" value="$(arg model)"/>
  </include>

  <node pkg="map_server" type="map_server" name="map_server" args="$(arg map_file)"/>
  <include file="$(find token_inspector)/launch/robot_navigation.launch">
    <arg name="model" value="$(arg model)"/>
    <arg name="move_forward_only" value="$(arg move_forward_only)"/>
  </include>

  <node if="$(arg open_rviz)" pkg="rviz" type="rviz" name="rviz_phase2"
        args="-d $(find token_inspector)/rviz/phase2.rviz"/>
</launch>
