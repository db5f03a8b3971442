<?xml version="1.0"?>
<package format="3">
  <name>token_inspector</name>
  <version>0.1.0</version>
  <description>Phase 2: localize in the known labyrinth, then visit every token by the shortest tour (inspector, scheduler_server, pathfinder).</description>
  <maintainer email="tokens@example.org">Token mission team</maintainer>
  <license>MIT</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>nav_msgs</depend>
  <depend>std_msgs</depend>
  <exec_depend>actionlib</exec_depend>
  <exec_depend>actionlib_msgs</exec_depend>
  <exec_depend>current_pos</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>grid_navigation</exec_depend>
  <exec_depend>map_files</exec_depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>move_base_msgs</exec_depend>
  <exec_depend>pixy_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-rospkg</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>token_detector</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <!-- custom_navigation.launch: the real map_server, amcl and move_base as turtlebot3_navigation starts them, with the planners param/move_base.yaml names. -->
  <exec_depend>amcl</exec_depend>
  <exec_depend>dwa_local_planner</exec_depend>
  <exec_depend>global_planner</exec_depend>
  <exec_depend>map_server</exec_depend>
  <exec_depend>move_base</exec_depend>
  <exec_depend>turtlebot3_bringup</exec_depend>
  <exec_depend>turtlebot3_navigation</exec_depend>
  <test_depend>python3-opencv</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>rostest</test_depend>
</package>
