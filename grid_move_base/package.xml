<?xml version="1.0"?>
<package format="3">
  <name>grid_move_base</name>
  <version>0.1.0</version>
  <description>Stand-in for move_base on plain Debian: the MoveBase action, make_plan and move_base_simple/goal, with an A* global planner on an inflated costmap, a scan-checked pure pursuit controller and recoveries.</description>
  <maintainer email="tokens@example.org">Token mission team</maintainer>
  <license>MIT</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>actionlib</exec_depend>
  <exec_depend>current_pos</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>move_base_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <test_depend>actionlib_msgs</test_depend>
  <test_depend>geometry_msgs</test_depend>
  <!-- The tests also drive labyrinth_sim's plain-Python robot and lidar. It is not declared
       here: labyrinth_sim depends on token_detector, whose phase 1 search runs this package's
       navigator, and catkin would see a cycle. -->
  <test_depend>map_files</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-rospkg</test_depend>
  <test_depend>rostest</test_depend>
</package>
