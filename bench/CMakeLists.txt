# Benchmarks (Google Benchmark): speed figures are printed here, never asserted in tests.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: bench/ skipped")
  return()
endif()
# Every bench_*.cpp becomes one benchmark executable linked to all of the core.
file(GLOB _benches CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp")
foreach(src ${_benches})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ers_core benchmark::benchmark benchmark::benchmark_main)
endforeach()
