cmake_minimum_required(VERSION 3.0.2)
project(labyrinth_sim)

find_package(catkin REQUIRED)

catkin_python_setup()

catkin_package()

catkin_install_python(PROGRAMS scripts/simulator scripts/world_map scripts/sim_teleport
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch rviz worlds DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/sensors.test)
  add_rostest(test/bad_world.test)
endif()
