<?xml version="1.0"?>
<package format="3">
  <name>labyrinth_sim</name>
  <version>0.1.0</version>
  <description>A 2D TurtleBot3 Burger labyrinth simulator with the real robot's topics and quirks: LDS-01, Raspberry Pi camera, Pixy, drifting odometry, /clock faster than real time.</description>
  <maintainer email="tokens@example.org">Token mission team</maintainer>
  <license>MIT</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>current_pos</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>grid_navigation</exec_depend>
  <exec_depend>map_files</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>pixy_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-rospkg</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>token_detector</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>token_inspector</test_depend>
  <test_depend>rostest</test_depend>
</package>
