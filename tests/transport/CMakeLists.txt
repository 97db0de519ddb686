# test_transport: the Qt transports and the robot link through real pseudo-terminals and TCP against the
# built ers-robot-sim. Only with the Qt transports and the robot simulator built.
if(NOT TARGET ers_transport OR NOT TARGET ers-robot-sim)
  message(STATUS "ers_transport or ers-robot-sim missing: tests/transport skipped")
  return()
endif()
file(GLOB _tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
ers_add_gtest(NAME test_transport SOURCES ${_tests} LIBS ers_transport ers_robot_service Qt6::Core
              RUN_SERIAL)
add_dependencies(test_transport ers-robot-sim)
