# One static library per block of the paper, so CMake enforces who may use whom:
#   common <- sim <- (tracking, recognition, fusion) <- pipeline;  link uses common only.
# Nothing under core/ uses Qt.
function(ers_core_library name)
  file(GLOB _srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
  if(NOT _srcs)
    # An area whose sources are not written yet still configures (an empty library).
    set(_srcs "${PROJECT_SOURCE_DIR}/core/common/empty_area.cpp")
  endif()
  add_library(${name} STATIC ${_srcs})
  add_library(ers::${name} ALIAS ${name})
  target_include_directories(${name} PUBLIC "${PROJECT_SOURCE_DIR}/core")
  target_compile_features(${name} PUBLIC cxx_std_20)
endfunction()

foreach(area common sim tracking recognition fusion link pipeline)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt")
    add_subdirectory(${area})
  endif()
endforeach()

# ers_core: everything, for the tools and the console.
add_library(ers_core INTERFACE)
foreach(area common sim tracking recognition fusion link pipeline)
  if(TARGET ers_${area})
    target_link_libraries(ers_core INTERFACE ers_${area})
  endif()
endforeach()
