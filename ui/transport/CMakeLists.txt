# ers_transport: Qt serial (QSerialPort) and TCP (QTcpSocket) transports feeding core/link, and RobotLink,
# the QObject the console talks to. No widgets.
if(NOT TARGET Qt6::SerialPort OR NOT TARGET Qt6::Network)
  message(STATUS "Qt6 SerialPort/Network not found: ers_transport skipped")
  return()
endif()
add_library(ers_transport STATIC
  transport.hpp transport.cpp
  port_discovery.hpp port_discovery.cpp
  serial_transport.hpp serial_transport.cpp
  tcp_transport.hpp tcp_transport.cpp
  robot_link.hpp robot_link.cpp)
set_target_properties(ers_transport PROPERTIES AUTOMOC ON)
target_include_directories(ers_transport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(ers_transport PUBLIC Qt6::Core Qt6::Network Qt6::SerialPort ers_link)
