<?xml version="1.0"?>
<package format="3">
  <name>token_mission</name>
  <version>0.1.0</version>
  <description>Whole-mission tools: the mission recorder, the mission report, the phase 1 benchmark table and acceptance test, and checks of the rviz views.</description>
  <maintainer email="tokens@example.org">Token mission team</maintainer>
  <license>MIT</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>current_pos</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>grid_navigation</exec_depend>
  <exec_depend>labyrinth_sim</exec_depend>
  <exec_depend>map_files</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-rospkg</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>token_detector</exec_depend>
  <exec_depend>token_inspector</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <test_depend>actionlib</test_depend>
  <test_depend>map_server</test_depend>
  <test_depend>move_base_msgs</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>rosnode</test_depend>
  <test_depend>rosparam</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rviz</test_depend>
  <test_depend>xvfb</test_depend>
</package>
