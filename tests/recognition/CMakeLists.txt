# Every test_*.cpp here joins one executable, test_recognition.
file(GLOB _tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
if(_tests)
  ers_add_gtest(NAME test_recognition SOURCES ${_tests} LIBS ers_recognition ers_pipeline)  # ers_pipeline: simulated frames (test_cascade_evaluator)
endif()
