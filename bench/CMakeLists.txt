# Benchmarks (Google Benchmark): run with scripts/bench.sh. Skipped when the library is absent.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found (Debian: libbenchmark-dev): benchmarks not built")
  return()
endif()

add_executable(bench_triangulation bench_triangulation.cpp)
target_link_libraries(bench_triangulation PRIVATE morphkit::core benchmark::benchmark)

add_executable(bench_arap bench_arap.cpp)
target_link_libraries(bench_arap PRIVATE morphkit::core benchmark::benchmark)

add_executable(bench_refinement bench_refinement.cpp)
target_link_libraries(bench_refinement PRIVATE morphkit::core benchmark::benchmark)

add_executable(bench_posture bench_posture.cpp)
target_link_libraries(bench_posture PRIVATE morphkit::core benchmark::benchmark)
