# Every test_*.cpp here joins one executable, test_link.
file(GLOB _tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
if(_tests)
  ers_add_gtest(NAME test_link SOURCES ${_tests} LIBS ers_link)
endif()
