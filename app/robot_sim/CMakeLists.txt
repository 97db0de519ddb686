# ers-robot-sim: the simulated robot at the far end of the link (pty, serial device or TCP).
# ers_robot_service: the same robot as a Qt-free library, so the console can run it in-process.
if(NOT EXISTS "${PROJECT_SOURCE_DIR}/core/sim/robot.cpp")
  message(STATUS "core/sim/robot.cpp not written yet: ers-robot-sim skipped")
  return()
endif()
add_library(ers_robot_service STATIC robot_service.cpp robot_channel.cpp)
target_include_directories(ers_robot_service PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ers_robot_service PUBLIC ers_link ers_sim ers_common util)

add_executable(ers-robot-sim main.cpp)
target_link_libraries(ers-robot-sim PRIVATE ers_robot_service)
install(TARGETS ers-robot-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
