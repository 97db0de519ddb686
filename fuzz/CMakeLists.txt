# libFuzzer targets (ERS_FUZZ=ON, configure with CMAKE_CXX_COMPILER=clang++). docs/fuzzing.md says how to run.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "ERS_FUZZ needs clang (configure with -DCMAKE_CXX_COMPILER=clang++): fuzz targets skipped")
  return()
endif()
add_executable(fuzz_frame_decoder fuzz_frame_decoder.cpp)
target_link_libraries(fuzz_frame_decoder PRIVATE ers_link)
target_compile_options(fuzz_frame_decoder PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer -g)
target_link_options(fuzz_frame_decoder PRIVATE -fsanitize=fuzzer,address,undefined)
# ers_link itself gets the sanitizers and coverage instrumentation too (fuzzer-no-link: no second main).
target_compile_options(ers_link PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
