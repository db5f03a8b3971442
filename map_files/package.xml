<?xml version="1.0"?>
<package format="3">
  <name>map_files</name>
  <version>0.1.0</version>
  <description>The mission's files as a plain-Python library: occupancy maps in the map_server format (YAML + PGM) and the token file (JSON), read with clear errors and written atomically, with no ROS import (current_pos.conversions turns maps into messages). token_detector saves both with it; the real map_server serves the map in phase 2.</description>
  <maintainer email="tokens@example.org">Token mission team</maintainer>
  <license>MIT</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <test_depend>python3-pytest</test_depend>
</package>
