<?xml version="1.0"?>
<package format="3">
  <name>token_bringup</name>
  <version>0.1.0</version>
  <description>What runs on the TurtleBot itself: turtlebot3_bringup (base and LDS-01), the Pixy driver and the Raspberry Pi camera with the seed's settings; and the patch that builds pixy_node against this workspace's pixy_msgs.</description>
  <maintainer email="tokens@example.org">Token mission team</maintainer>
  <license>MIT</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>hls_lfcd_lds_driver</exec_depend>
  <exec_depend>pixy_msgs</exec_depend>
  <exec_depend>pixy_node</exec_depend>
  <exec_depend>raspicam_node</exec_depend>
  <exec_depend>turtlebot3_bringup</exec_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-rospkg</test_depend>
</package>
