find_package(GTest REQUIRED)
include(GoogleTest)

# ers_add_gtest(NAME test_x SOURCES a.cpp b.cpp LIBS ers_sim [LABELS slow] [RUN_SERIAL])
# One executable per area; CTest sees each GoogleTest case (discovered when the tests run).
# RUN_SERIAL: the cases measure real time (link loss within 1 s, fail-safe stops), so CTest runs them alone
# rather than beside a CPU-heavy test on a 2-core machine.
set(ERS_TEST_SUPPORT_DIR "${CMAKE_CURRENT_SOURCE_DIR}/support")
function(ers_add_gtest)
  cmake_parse_arguments(T "RUN_SERIAL" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES} "${ERS_TEST_SUPPORT_DIR}/per_process_tmpdir.cpp")
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${T_NAME} PRIVATE ERS_TEST_BINARY_DIR="${CMAKE_BINARY_DIR}"
                                               ERS_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  # The property list reaches CTest flattened into one list, so an empty value (no LABELS) would shift
  # every later key onto the wrong value: RUN_SERIAL and ENVIRONMENT were silently lost that way.
  set(_props ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  if(T_LABELS)
    list(APPEND _props LABELS "${T_LABELS}")
  endif()
  if(T_RUN_SERIAL)
    list(APPEND _props RUN_SERIAL TRUE)
  endif()
  gtest_discover_tests(${T_NAME} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60 PROPERTIES ${_props})
endfunction()

file(GLOB _areas LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(dir ${_areas})
  if(IS_DIRECTORY "${dir}" AND EXISTS "${dir}/CMakeLists.txt")
    add_subdirectory("${dir}")
  endif()
endforeach()

# The style the project keeps (.clang-format): a test, so a file that drifts fails the suite, named.
find_program(ERS_CLANG_FORMAT NAMES clang-format clang-format-14)
if(ERS_CLANG_FORMAT)
  add_test(NAME style.clang_format
           COMMAND "${CMAKE_COMMAND}" -DCLANG_FORMAT=${ERS_CLANG_FORMAT} -DROOT=${CMAKE_SOURCE_DIR}
                   -P "${ERS_TEST_SUPPORT_DIR}/check_format.cmake")
  set_tests_properties(style.clang_format PROPERTIES LABELS style)
else()
  message(STATUS "clang-format not found: the style test (style.clang_format) is not registered")
endif()
