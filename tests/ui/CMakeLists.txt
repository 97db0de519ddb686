# test_ui: the operator console under QTest (QT_QPA_PLATFORM=offscreen), only when the console is built.
if(NOT TARGET ers_ui OR NOT TARGET Qt6::Test)
  message(STATUS "tests/ui skipped (no ers_ui or no Qt6::Test)")
  return()
endif()
add_executable(test_ui test_console.cpp "${ERS_TEST_SUPPORT_DIR}/per_process_tmpdir.cpp"
                       "${PROJECT_SOURCE_DIR}/resources/console.qrc")
target_link_libraries(test_ui PRIVATE ers_ui Qt6::Test)
set_target_properties(test_ui PROPERTIES AUTOMOC ON AUTORCC ON)
target_compile_definitions(test_ui PRIVATE ERS_TEST_BINARY_DIR="${CMAKE_BINARY_DIR}"
                                           ERS_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# One CTest test per QTest function, so a failure names the behaviour. The functions are read from the
# source (every `void name() {` slot but QTest's own initTestCase / cleanup*), so a new test cannot be left
# out of CTest: until session 14 a hand-kept list missed three recognition-panel tests.
set(_src "${CMAKE_CURRENT_SOURCE_DIR}/test_console.cpp")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_src}")
file(STRINGS "${_src}" _slots REGEX "^    void [A-Za-z0-9_]+\\(\\) {")
set(_count 0)
foreach(line IN LISTS _slots)
  string(REGEX REPLACE "^    void ([A-Za-z0-9_]+)\\(\\).*" "\\1" fn "${line}")
  if(fn MATCHES "^(initTestCase|cleanupTestCase|init|cleanup)$")
    continue()
  endif()
  add_test(NAME ui.${fn} COMMAND test_ui ${fn})
  set_tests_properties(ui.${fn} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 60 LABELS ui)
  math(EXPR _count "${_count} + 1")
endforeach()
if(_count EQUAL 0)
  message(FATAL_ERROR "tests/ui: no QTest functions found in ${_src} (the slot pattern no longer matches)")
endif()
