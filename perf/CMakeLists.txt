# Benchmarks (GRANMIX_ENABLE_PERF=ON): see perf/RESULTS.md for the commands and the numbers.
#   granmix_bench_kernels  Google Benchmark micro-benchmarks, one per kernel, N = 1.6k, 16k, 160k
#   granmix_bench_scene    whole scene: the settled, stirred paper bed (and its z replicas)
#   granmix_bench_analysis the per-row analysis, each measure alone (Pi, <Y>/H_PB, Lacey, NNM,
#                          Doucet), on the settled bed's snapshot, N = 1.6k, 16k, 160k
# The settled bed is made once (a few minutes) and cached in ${CMAKE_BINARY_DIR}/perf-cache
# (override at run time with GRANMIX_PERF_CACHE=DIR or --cache-dir).
# Google Benchmark (Debian: libbenchmark-dev) is needed by granmix_bench_kernels and
# granmix_bench_analysis.
find_package(benchmark QUIET)

add_library(granmix_perf_common STATIC common/bench_common.cpp)
target_include_directories(granmix_perf_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(granmix_perf_common PUBLIC granmix_scene granmix_core PRIVATE granmix_warnings)
target_compile_definitions(granmix_perf_common PRIVATE GRANMIX_PERF_CACHE_DIR="${CMAKE_BINARY_DIR}/perf-cache")

add_executable(granmix_bench_scene bench_scene.cpp)
target_link_libraries(granmix_bench_scene PRIVATE granmix_perf_common CLI11::CLI11 granmix_warnings)

# A CUDA build times the whole scene only (perf/device_check.sh on a GPU machine): the
# micro-benchmarks and the collision error are host measurements, made in a CPU build.
if(GRANMIX_HAVE_CUDA)
  return()
endif()

if(benchmark_FOUND)
  add_executable(granmix_bench_kernels bench_kernels.cpp)
  target_link_libraries(granmix_bench_kernels PRIVATE granmix_perf_common granmix_kernels benchmark::benchmark granmix_warnings)
  add_executable(granmix_bench_analysis bench_analysis.cpp)
  target_link_libraries(granmix_bench_analysis PRIVATE granmix_perf_common granmix_analysis benchmark::benchmark granmix_warnings)
else()
  message(WARNING "granmix: Google Benchmark not found (libbenchmark-dev): granmix_bench_kernels and granmix_bench_analysis are not built")
endif()

# Binary-collision error against dt (the speed-against-error table; perf/speed_vs_error.py).
add_executable(granmix_impact_error impact_error.cpp)
target_link_libraries(granmix_impact_error PRIVATE granmix_scene granmix_core CLI11::CLI11 granmix_warnings)
