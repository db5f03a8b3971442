<?xml version="1.0"?>
<package format="3">
  <name>particle_localization</name>
  <version>0.1.0</version>
  <description>The likelihood-field laser model (amcl's sensor model) as a plain-Python library: phase 2's localization gate and the benchmarks score scans against a map with it while the real amcl localizes.</description>
  <maintainer email="tokens@example.org">Token mission team</maintainer>
  <license>MIT</license>
  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <test_depend>python3-pytest</test_depend>
</package>
