# Benchmarks (Google Benchmark): run with scripts/bench.sh. Skipped when the library is absent.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found (Debian: libbenchmark-dev): benchmarks not built")
  return()
endif()

add_executable(bench_triangulation bench_triangulation.cpp)
target_link_libraries(bench_triangulation PRIVATE morphkit::core benchmark::benchmark)
