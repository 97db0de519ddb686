# Every test_*.cpp here joins one executable, test_link.
file(GLOB _tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
if(_tests)
  ers_add_gtest(NAME test_link SOURCES ${_tests} LIBS ers_link)
endif()

# A short libFuzzer run of the decoder when clang++ is installed (skipped, not failed, without it).
add_test(NAME link_fuzz_decoder_short
         COMMAND "${PROJECT_SOURCE_DIR}/fuzz/run_short_fuzz.sh" "${PROJECT_SOURCE_DIR}"
                 "${CMAKE_BINARY_DIR}/fuzz-short" 15)
set_tests_properties(link_fuzz_decoder_short PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS "fuzz")
