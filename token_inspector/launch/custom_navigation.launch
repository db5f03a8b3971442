<launch>
  <!-- Navigation for phase 2: the saved map, localization (amcl) and move_base, plus rviz.
       stack real: map_server, and amcl and move_base as turtlebot3_navigation starts them, with
       this package's param/amcl.yaml and param/move_base.yaml over TurtleBot3's parameters;
       stand_ins: the workspace's map_files, particle_localization and grid_move_base. -->
  <arg name="map_file" default="$(env HOME)/killerrobot/saved-map.yaml" doc="Location of the map file (map_server YAML) from phase 1"/>
  <arg name="stack" default="real" doc="real: map_server, amcl and move_base (turtlebot3_navigation, our parameters over its); stand_ins: the workspace's map server, amcl and move_base stand-ins"/>
  <arg name="robot_description" default="true" doc="Publish the Burger's frames from its URDF (turtlebot3_remote.launch), as on the robot; the simulator publishes its own"/>
  <arg name="model" default="$(optenv TURTLEBOT3_MODEL burger)" doc="TurtleBot3 model for turtlebot3's launch files"/>
  <arg name="open_rviz" default="true" doc="Open rviz with the phase 2 view"/>
  <arg name="move_forward_only" default="false" doc="Only move forward (the real move_base's DWA planner gets no backward speeds)"/>

  <include if="$(arg robot_description)" file="$(find turtlebot3_bringup)/launch/turtlebot3_remote.launch">
    <arg name="model" value="$(arg model)"/>
  </include>

  <!-- Inside these groups roslaunch resolves only the chosen stack's $(find ...). -->
  <group if="$(eval stack == 'real')">
    <node pkg="map_server" type="map_server" name="map_server" args="$(arg map_file)"/>
    <include file="$(find turtlebot3_navigation)/launch/amcl.launch"/>
    <rosparam ns="amcl" command="load" file="$(find token_inspector)/param/amcl.yaml"/>
  </group>
  <group if="$(eval stack == 'stand_ins')">
    <include file="$(find map_files)/launch/map_server.launch">
      <arg name="map_file" value="$(arg map_file)"/>
    </include>
    <include file="$(find particle_localization)/launch/amcl.launch"/>
  </group>
  <include file="$(find token_inspector)/launch/move_base.launch">
    <arg name="stack" value="$(arg stack)"/>
    <arg name="model" value="$(arg model)"/>
    <arg name="move_forward_only" value="$(arg move_forward_only)"/>
  </include>

  <node if="$(arg open_rviz)" pkg="rviz" type="rviz" name="rviz_phase2"
        args="-d $(find token_inspector)/rviz/phase2.rviz"/>
</launch>
