<?xml version="1.0"?>
<package format="3">
  <name>token_detector</name>
  <version>0.1.0</version>
  <description>Phase 1: map the labyrinth by left-wall following, detect red tokens with the Raspberry Pi camera and the Pixy, save map and token positions.</description>
  <maintainer email="tokens@example.org">Token mission team</maintainer>
  <license>MIT</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>actionlib</exec_depend>
  <exec_depend>actionlib_msgs</exec_depend>
  <exec_depend>current_pos</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>grid_navigation</exec_depend>
  <exec_depend>map_files</exec_depend>
  <exec_depend>move_base_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>pixy_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-rospkg</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <!-- custom_slam.launch: turtlebot3_slam starts gmapping (without depending on it) and turtlebot3_remote.launch. -->
  <exec_depend>gmapping</exec_depend>
  <exec_depend>turtlebot3_bringup</exec_depend>
  <exec_depend>turtlebot3_slam</exec_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>rosbag</test_depend>
  <test_depend>rosgraph</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>std_srvs</test_depend>
</package>
