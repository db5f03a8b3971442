<launch>
  <!-- amcl and move_base of one robot, as turtlebot3_navigation starts them, with this package's
       param/amcl.yaml and param/move_base.yaml over TurtleBot3's parameters, on the one map
       that map_server serves on /map. A team robot (robot:=tb3_0) gets them in its namespace,
       reading its own scan and odometry and using its prefixed frames (tb3_0/odom,
       tb3_0/base_footprint, tb3_0/base_scan); every robot's amcl places its odom in the shared
       map frame. -->
  <arg name="robot" default="" doc="Name of a team robot: its namespace and frame prefix (empty: the robot alone, with the real robot's names)"/>
  <arg name="model" default="$(optenv TURTLEBOT3_MODEL burger)" doc="TurtleBot3 model for turtlebot3's launch files"/>
  <arg name="move_forward_only" default="false" doc="Only move forward (the real move_base's DWA planner gets no backward speeds)"/>
  <arg name="initial_pose_x" default="0.0" doc="amcl's first estimate, x in the map frame (m)"/>
  <arg name="initial_pose_y" default="0.0" doc="amcl's first estimate, y in the map frame (m)"/>
  <arg name="initial_pose_a" default="0.0" doc="amcl's first estimate, yaw in the map frame (rad)"/>
  <arg name="local_costmap_scan" default="scan" doc="LaserScan topic the local costmap marks and clears obstacles from (a team robot: scan_with_teammates, its scan with the team mates in it)"/>
  <arg name="prefix" value="$(eval robot + '/' if robot else '')"/>

  <group ns="$(eval '/' + robot)">
    <remap from="map" to="/map"/>
    <remap from="static_map" to="/static_map"/>
    <include file="$(find turtlebot3_navigation)/launch/amcl.launch">
      <arg name="initial_pose_x" value="$(arg initial_pose_x)"/>
      <arg name="initial_pose_y" value="$(arg initial_pose_y)"/>
      <arg name="initial_pose_a" value="$(arg initial_pose_a)"/>
    </include>
    <rosparam ns="amcl" command="load" file="$(find token_inspector)/param/amcl.yaml"/>
    <param name="amcl/odom_frame_id" value="$(arg prefix)odom"/>
    <param name="amcl/base_frame_id" value="$(arg prefix)base_footprint"/>
    <include file="$(find token_inspector)/launch/move_base.launch">
      <arg name="model" value="$(arg model)"/>
      <arg name="move_forward_only" value="$(arg move_forward_only)"/>
    </include>
    <param name="move_base/global_costmap/robot_base_frame" value="$(arg prefix)base_footprint"/>
    <param name="move_base/local_costmap/robot_base_frame" value="$(arg prefix)base_footprint"/>
    <param name="move_base/local_costmap/global_frame" value="$(arg prefix)odom"/>
    <param name="move_base/global_costmap/scan/sensor_frame" value="$(arg prefix)base_scan"/>
    <param name="move_base/local_costmap/scan/sensor_frame" value="$(arg prefix)base_scan"/>
    <param name="move_base/local_costmap/scan/topic" value="$(arg local_costmap_scan)"/>
  </group>
</launch>
