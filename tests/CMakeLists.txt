find_package(GTest REQUIRED)
include(GoogleTest)

# The GoogleTest main of every suite (test_main.cpp: the granmix binary's process-wide settings,
# Kokkos around the tests, a suite's hooks from test_main.hpp), compiled once. Its folder is an
# include root of every suite that links it ("test_main.hpp").
add_library(granmix_test_main OBJECT test_main.cpp)
target_include_directories(granmix_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(granmix_test_main PUBLIC granmix::kokkos GTest::gtest PRIVATE granmix_warnings)
target_compile_options(granmix_test_main PRIVATE -O0)

# Kernel tests: one body per file, compiled once; the executable runs on the backend chosen
# at run time (--backend=serial|openmp, read by backend.cpp's hooks), and CTest runs it on
# Serial and on OpenMP at 1 and 2 threads (see granmix_add_backend_tests).
add_executable(granmix_kernel_tests
  backend.cpp
  test_contact_law.cpp
  test_bar_geometry.cpp
  test_impacts.cpp
  test_neighbors.cpp
  test_gear.cpp
  test_verlet.cpp
  test_determinism.cpp
  test_restart.cpp
  test_bar_drive.cpp
  test_guard.cpp
  test_float_index.cpp
  test_contact_batches.cpp
  test_wall_list.cpp
)
# granmix_driver: the backend's name and its dispatch (src/driver/dispatch_backend.hpp).
target_link_libraries(granmix_kernel_tests PRIVATE granmix_test_main granmix_core granmix_driver GTest::gtest granmix_warnings)
# The files whose tests drive the engine through Simulation (compiled once, in src/, at the
# build's level) and check its results in a few host loops are compiled at -O0, as the host
# suites are (below); the files that instantiate kernels themselves (contact batches,
# neighbors, float index) or integrate a reference (impacts) keep the build's level.
set_source_files_properties(test_contact_law.cpp test_bar_geometry.cpp test_gear.cpp test_verlet.cpp
                            test_determinism.cpp test_restart.cpp test_bar_drive.cpp test_guard.cpp
                            test_wall_list.cpp backend.cpp
                            PROPERTIES COMPILE_OPTIONS -O0)
if(GRANMIX_SANITIZE)
  # These files instantiate the step loop's kernels themselves, and the linker keeps one copy
  # of each instantiation (the first object's, not src/simulation.cpp's): without the same
  # flag as there (src/CMakeLists.txt) the whole entry ran the slow copies.
  set_source_files_properties(test_contact_batches.cpp test_neighbors.cpp test_float_index.cpp
                              PROPERTIES COMPILE_OPTIONS -fno-sanitize-address-use-after-scope)
endif()

function(granmix_add_backend_tests exe)
  add_test(NAME ${exe}.serial COMMAND ${exe} --backend=serial)
  set_tests_properties(${exe}.serial PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false")
  if(GRANMIX_HAVE_OPENMP)
    foreach(t 1 2)
      add_test(NAME ${exe}.openmp${t} COMMAND ${exe} --backend=openmp --kokkos-threads=${t})
      # PROCESSORS: under ctest -j 2 the 2-thread entry runs alone; beside another test its
      # threads' barriers wait on a descheduled thread (measured on the shared 2-core machine at
      # -j 2: 474 s, against 42 s for the 1-thread entry).
      set_tests_properties(${exe}.openmp${t} PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false" PROCESSORS ${t})
    endforeach()
  endif()
endfunction()
granmix_add_backend_tests(granmix_kernel_tests)

# The host-side suites (scene, I/O, analysis, study, app, fuzz) are compiled at -O0: their work
# is in the libraries they link (built at the build's own level) and in the granmix binary they
# start, while their own code is GoogleTest macros and set-up, which the optimiser took 60-70 %
# of the compile time for (tests/scene/test_parse.cpp: Release 10.4 s of CPU at -O3, 4.3 s at
# -O0; instrumented 26.7 s at -O2, 8.1 s at -O0). The kernel and hard suites keep the build's
# level: they run the kernels, or brute-force references over 20k particles, in their own code.
function(granmix_host_test_options target)
  target_compile_options(${target} PRIVATE -O0)
endfunction()

# Every suite folder must have its CMakeLists.txt: a missing one is a configure error, not a
# suite dropped silently.
set(granmix_test_suites scene io app analysis fuzz hard study)
foreach(part ${granmix_test_suites})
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
