# The `ers` CLI: every cmd_*.cpp registers one subcommand.
file(GLOB ERS_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/ers/*.cpp")
add_executable(ers ${ERS_CLI_SOURCES})
target_link_libraries(ers PRIVATE ers_core)
target_include_directories(ers PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/ers")
install(TARGETS ers RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/robot_sim/CMakeLists.txt")
  add_subdirectory(robot_sim)
endif()
if(ERS_BUILD_UI AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/console/CMakeLists.txt")
  add_subdirectory(console)
endif()
