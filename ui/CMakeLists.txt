# Qt side of ERS. transport/: Qt serial and TCP transports feeding core/link (no widgets).
# widgets/ and the rest: the operator console's widgets, a thin shell over the core.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
set(CMAKE_AUTOUIC ON)
foreach(part transport widgets)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt")
    add_subdirectory(${part})
  endif()
endforeach()
