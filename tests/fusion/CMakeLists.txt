# Every test_*.cpp here joins one executable, test_fusion. The geometry floors render frames, so the
# simulator and the fusion evaluation (ers_pipeline) come along.
file(GLOB _tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
if(_tests)
  ers_add_gtest(NAME test_fusion SOURCES ${_tests} LIBS ers_fusion ers_pipeline)
endif()
