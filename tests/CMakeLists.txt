find_package(GTest REQUIRED)
include(GoogleTest)

# The GoogleTest main of every suite (test_main.cpp: the granmix binary's process-wide settings,
# Kokkos around the tests, a suite's hooks from test_main.hpp), compiled once. Its folder is an
# include root of every suite that links it ("test_main.hpp").
add_library(granmix_test_main OBJECT test_main.cpp)
target_include_directories(granmix_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(granmix_test_main PUBLIC granmix::kokkos GTest::gtest PRIVATE granmix_warnings)

# The host-side suites (scene, I/O, analysis, study, app, fuzz) are compiled at -O0: their work
# is in the libraries they link (built at the build's own level) and in the granmix binary they
# start, while their own code is GoogleTest macros and set-up, which the optimiser took 60-70 %
# of the compile time for (tests/scene/test_parse.cpp: Release 10.4 s of CPU at -O3, 4.3 s at
# -O0; instrumented 26.7 s at -O2, 8.1 s at -O0). The kernel and hard suites keep the build's
# level: they run the kernels, or brute-force references over 20k particles, in their own code,
# and the linker keeps the first object's copy of an inline function that the engine shares
# with them (Kokkos's View members, the contact law): kernel-test files at -O0 made the
# instrumented Serial kernel entry 1.5x slower (118 s against 79 s).
function(granmix_host_test_options target)
  target_compile_options(${target} PRIVATE -O0)
endfunction()

# Every suite folder must have its CMakeLists.txt: a missing one is a configure error, not a
# suite dropped silently.
set(granmix_test_suites kernels scene io app analysis fuzz hard study)
# A CUDA build's programs need a GPU to start (Kokkos initializes every backend it was built
# with): it builds the kernel suite only, to be run on a GPU machine (perf/device_check.sh),
# and registers no test that could not run where it is built.
set(granmix_built_suites ${granmix_test_suites})
if(GRANMIX_HAVE_CUDA)
  set(granmix_built_suites kernels)
endif()
foreach(part ${granmix_built_suites})
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    message(FATAL_ERROR "granmix tests: tests/${part}/CMakeLists.txt is missing (the ${part} suite would not be built)")
  endif()
  add_subdirectory(${part})
endforeach()
# A suite folder not in the list above is an error too.
file(GLOB granmix_test_entries LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(entry ${granmix_test_entries})
  list(FIND granmix_test_suites "${entry}" listed)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${entry} AND listed EQUAL -1)
    message(FATAL_ERROR "granmix tests: tests/${entry}/ is not a listed suite (add it to tests/CMakeLists.txt)")
  endif()
endforeach()
