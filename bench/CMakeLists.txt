# The start-up floor of bench/startup.py: an empty program, without and with OpenCV.
add_executable(startup_floor startup_floor.cpp)
add_executable(startup_floor_opencv startup_floor.cpp)
target_compile_definitions(startup_floor_opencv PRIVATE MORPHKIT_FLOOR_OPENCV)
target_link_libraries(startup_floor_opencv PRIVATE morphkit_opencv)

# Benchmarks (Google Benchmark): run with scripts/bench.sh. Skipped when the library is absent.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found (Debian: libbenchmark-dev): benchmarks not built")
  return()
endif()

# One executable per bench_<name>.cpp.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE morphkit::core benchmark::benchmark)
endforeach()
