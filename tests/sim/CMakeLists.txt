# Every test_*.cpp here joins one executable, test_sim.
file(GLOB _tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
if(_tests)
  ers_add_gtest(NAME test_sim SOURCES ${_tests} LIBS ers_sim)
  # Its CLI tests run bin/ers: building the tests alone must not leave them a stale binary.
  add_dependencies(test_sim ers)
endif()
