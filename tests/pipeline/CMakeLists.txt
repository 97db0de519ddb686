# Every test_*.cpp here joins one executable, test_pipeline.
file(GLOB _tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
if(_tests)
  ers_add_gtest(NAME test_pipeline SOURCES ${_tests} LIBS ers_pipeline ers_link)
  # Its CLI tests run bin/ers: building the tests alone must not leave them a stale binary.
  add_dependencies(test_pipeline ers)
endif()
