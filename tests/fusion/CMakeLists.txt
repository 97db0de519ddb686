# Every test_*.cpp here joins one executable, test_fusion.
file(GLOB _tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
if(_tests)
  ers_add_gtest(NAME test_fusion SOURCES ${_tests} LIBS ers_fusion)
endif()
