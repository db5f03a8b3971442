cmake_minimum_required(VERSION 3.0.2)
project(token_mission)

find_package(catkin REQUIRED)

catkin_python_setup()

catkin_package()

catkin_install_python(PROGRAMS scripts/mission_recorder scripts/mission_report scripts/run_mission
  scripts/bench_phase1.py scripts/bench_mission.py scripts/bench_phase2.py scripts/bench_tour.py
  scripts/bench_gate.py scripts/bench_camera.py scripts/bench_simulation.py scripts/bench_stuck.py
  scripts/bench_faults.py scripts/bench_scan_agreement.py scripts/bench_team.py scripts/make_detection_bag.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/rviz_simulation_view.test)
  add_rostest(test/rviz_phase1_view.test)
  add_rostest(test/rviz_phase2_view.test)
  add_rostest(test/phase1_small.test)
  add_rostest(test/phase2_lab.test)
  add_rostest(test/phase2_lab_5token.test)
endif()
