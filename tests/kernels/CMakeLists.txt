# Kernel tests (CTest names "kernels.*"): one body per file, compiled once; the executable runs
# on the backend chosen at run time (--backend=serial|openmp, read by backend.cpp's hooks), and
# CTest runs it on Serial and on OpenMP at 1 and 2 threads: kernels.serial, kernels.openmp1,
# kernels.openmp2.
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
  test_storage_order.cpp
)
# granmix_kernels: <kernels/...> (first, so that its root comes before tests/, the shared main's
# include root, which holds this folder); granmix_driver: the backend's name and its dispatch
# (src/driver/dispatch_backend.hpp).
target_link_libraries(granmix_kernel_tests PRIVATE granmix_kernels granmix_test_main granmix_core granmix_driver GTest::gtest
                                                   granmix_warnings)
# The test files are compiled as two unity sources (CMake's UNITY_BUILD, grouped): each file
# alone compiled the same Kokkos and engine headers and their instantiations again (measured,
# instrumented build, CPU seconds: the ten files that drive the engine 85.5 s apart, 31.5 s as
# one source; the three that instantiate the step loop's kernels 70.6 s apart, 57.0 s as one).
# A file-local name is then shared with the rest of its group: constants common to the tests
# go to helpers.hpp. backend.cpp (the suite's hooks) stays alone.
set_target_properties(granmix_kernel_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
set_source_files_properties(test_contact_law.cpp test_bar_geometry.cpp test_impacts.cpp test_gear.cpp test_verlet.cpp
                            test_determinism.cpp test_restart.cpp test_bar_drive.cpp test_guard.cpp test_wall_list.cpp
                            test_storage_order.cpp
                            PROPERTIES UNITY_GROUP engine_driving)
set_source_files_properties(test_neighbors.cpp test_float_index.cpp test_contact_batches.cpp
                            PROPERTIES UNITY_GROUP kernel_instantiating)
if(GRANMIX_SANITIZE)
  # Some of these files instantiate the step loop's kernels themselves, and the linker keeps
  # one copy of each instantiation (the first object's, not src/simulation.cpp's): without the
  # same flag as there (src/CMakeLists.txt) the whole entry ran the slow copies. The whole
  # suite takes it (the unity sources mix the files).
  target_compile_options(granmix_kernel_tests PRIVATE -fno-sanitize-address-use-after-scope)
endif()

# One executable, three entries: the same bodies on each backend and thread count. A CUDA
# build registers none: its executable needs a GPU to start at all (Kokkos initializes every
# backend it was built with), so it is only compiled here and run by perf/device_check.sh on
# a GPU machine, there on cuda, serial and openmp.
if(GRANMIX_HAVE_CUDA)
  return()
endif()
add_test(NAME kernels.serial COMMAND granmix_kernel_tests --backend=serial)
set_tests_properties(kernels.serial PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false")
if(GRANMIX_HAVE_OPENMP)
  foreach(t 1 2)
    add_test(NAME kernels.openmp${t} COMMAND granmix_kernel_tests --backend=openmp --kokkos-threads=${t})
    # PROCESSORS: under ctest -j 2 the 2-thread entry runs alone; beside another test its
    # threads' barriers wait on a descheduled thread (measured on the shared 2-core machine at
    # -j 2: 474 s, against 42 s for the 1-thread entry).
    set_tests_properties(kernels.openmp${t} PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false" PROCESSORS ${t})
  endforeach()
endif()
