ers_add_gtest(NAME test_common SOURCES test_json.cpp test_opencv_error.cpp LIBS ers_common)
