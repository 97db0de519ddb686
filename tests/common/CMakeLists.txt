ers_add_gtest(NAME test_common SOURCES test_json.cpp LIBS ers_common)
