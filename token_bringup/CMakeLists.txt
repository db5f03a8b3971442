cmake_minimum_required(VERSION 3.0.2)
project(token_bringup)

find_package(catkin REQUIRED)
catkin_package()

install(DIRECTORY launch patches DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
