# granmix_io tests: write/read round trips, an independent h5py + XML check of the file and
# its XDMF sidecar, a kill -9 crash test, error reporting, append (restart) mode and the
# checkpoint's optional t = 0 positions: one CTest test, io.all.
add_executable(granmix_io_tests
  io_test_support.cpp
  test_append.cpp
  test_checkpoint.cpp
  test_crash.cpp
  test_errors.cpp
  test_independent_reader.cpp
  test_output_file.cpp
  test_snapshot.cpp
  test_xdmf_frames.cpp
)
target_link_libraries(granmix_io_tests PRIVATE granmix_test_main granmix_io GTest::gtest granmix_warnings)

# The independent reader: Debian's python3-h5py lives under /usr/bin/python3 (a pyenv or venv
# python found first on PATH usually lacks it). Without h5py those checks are skipped, except
# under CI=true in the environment (.ci/run sets it), where they fail.
set(GRANMIX_H5PY_PYTHON "/usr/bin/python3" CACHE FILEPATH "Python 3 with h5py and numpy, for the io tests")
execute_process(COMMAND ${GRANMIX_H5PY_PYTHON} -c "import h5py, numpy"
                RESULT_VARIABLE granmix_h5py_status OUTPUT_QUIET ERROR_QUIET)
if(granmix_h5py_status EQUAL 0)
  set(granmix_io_python "${GRANMIX_H5PY_PYTHON}")
else()
  set(granmix_io_python "")
  message(STATUS "granmix io tests: no h5py under ${GRANMIX_H5PY_PYTHON}; the h5py checks will be skipped")
endif()
target_compile_definitions(granmix_io_tests PRIVATE
  GRANMIX_IO_PYTHON="${granmix_io_python}"
  GRANMIX_IO_CHECK_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/check_output.py")

add_test(NAME io.all COMMAND granmix_io_tests)
set_tests_properties(io.all PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false")
granmix_host_test_options(granmix_io_tests)
