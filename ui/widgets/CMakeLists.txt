# ers_ui: the operator console's widgets, panels and controllers (issue 7), a thin Qt shell over the core.
# Panels never own devices or run the pipeline: ConsoleController owns the Pipeline (on its worker thread),
# RobotLink owns the port and the link supervisor, ConsoleSession wires the two, MainWindow wires the panels.
find_package(Qt6 COMPONENTS Core Gui Widgets Network SerialPort Charts)
if(NOT Qt6Charts_FOUND OR NOT Qt6SerialPort_FOUND)
  message(WARNING "Qt6 Charts or SerialPort missing: the console (ers_ui, ers-console) is skipped")
  return()
endif()
file(GLOB ERS_UI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
add_library(ers_ui STATIC ${ERS_UI_SOURCES})
target_include_directories(ers_ui PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ers_ui PUBLIC ers_core ers_transport Qt6::Core Qt6::Gui Qt6::Widgets Qt6::Network Qt6::SerialPort
                                    Qt6::Charts)
# The in-process simulated robot (app/robot_sim, defined after ui/ under the same condition as below).
# Linked by name (not a generator expression) so the build tracks it as a real dependency.
if(EXISTS "${PROJECT_SOURCE_DIR}/core/sim/robot.cpp" AND EXISTS "${PROJECT_SOURCE_DIR}/app/robot_sim/CMakeLists.txt")
  target_link_libraries(ers_ui PUBLIC ers_robot_service)
  target_include_directories(ers_ui PUBLIC "${PROJECT_SOURCE_DIR}/app/robot_sim")
  target_compile_definitions(ers_ui PUBLIC ERS_HAVE_ROBOT_SERVICE=1)
else()
  target_compile_definitions(ers_ui PUBLIC ERS_HAVE_ROBOT_SERVICE=0)
endif()
