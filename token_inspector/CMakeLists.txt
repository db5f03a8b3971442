cmake_minimum_required(VERSION 3.0.2)
project(token_inspector)

find_package(catkin REQUIRED COMPONENTS message_generation nav_msgs std_msgs)

catkin_python_setup()

add_message_files(FILES GivingWay.msg TokenClaim.msg)
add_service_files(FILES GimmeGoal.srv GimmePath.srv GimmePathLength.srv SkipToken.srv TeamGoal.srv)
generate_messages(DEPENDENCIES nav_msgs std_msgs)

catkin_package(CATKIN_DEPENDS message_runtime nav_msgs std_msgs)

catkin_install_python(PROGRAMS scripts/inspector scripts/pathfinder scripts/scheduler_server scripts/team_planner
  scripts/teammate_scan
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch param rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/scheduler.test)
  add_rostest(test/team_scheduler.test)
endif()
