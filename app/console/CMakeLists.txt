# ers-console: the operator console (issue 7). Opens a window when a display is there, runs headless
# (same controller, no window) when there is none.
if(NOT TARGET ers_ui)
  message(STATUS "ers_ui not built (Qt Charts / SerialPort missing): ers-console skipped")
  return()
endif()
add_executable(ers-console main.cpp console_options.cpp console_runs.cpp
                           "${PROJECT_SOURCE_DIR}/resources/console.qrc")
target_link_libraries(ers-console PRIVATE ers_ui)
set_target_properties(ers-console PROPERTIES AUTORCC ON)  # the window icon (console.qrc); not inherited from ui/
install(TARGETS ers-console RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
