cmake_minimum_required(VERSION 3.16)
project(granmix VERSION 0.1.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The OpenMP+Serial Kokkos made by .ci/setup is found by default; any other with -DKokkos_ROOT=...
list(APPEND CMAKE_PREFIX_PATH "$ENV{GRANMIX_DEPS}/kokkos" "/opt/granmix-deps/kokkos")
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(GRANMIX_ENABLE_TESTS "Build the GoogleTest suite" ON)
option(GRANMIX_ENABLE_PERF "Build the benchmarks in perf/" ON)
option(GRANMIX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GRANMIX_NATIVE "Tune for the build machine's CPU (-march=native): wider SIMD in the Gear kernels" ON)

include(GranmixKokkos)
include(CheckCXXSymbolExists)
get_target_property(_kk_inc granmix_kokkos INTERFACE_INCLUDE_DIRECTORIES)
find_file(GRANMIX_KOKKOS_CONFIG_H KokkosCore_config.h PATHS ${Kokkos_INCLUDE_DIRS} ${Kokkos_DIR}/../../../include NO_DEFAULT_PATH)
if(NOT GRANMIX_KOKKOS_CONFIG_H)
  find_file(GRANMIX_KOKKOS_CONFIG_H KokkosCore_config.h PATH_SUFFIXES trilinos)
endif()
# Sets OUT to ON when Kokkos's configuration header defines the backend macro MACRO, else OFF.
function(granmix_kokkos_backend MACRO OUT)
  file(STRINGS "${GRANMIX_KOKKOS_CONFIG_H}" defined REGEX "^#define ${MACRO}$")
  if(defined)
    set(${OUT} ON PARENT_SCOPE)
  else()
    set(${OUT} OFF PARENT_SCOPE)
  endif()
endfunction()
granmix_kokkos_backend(KOKKOS_ENABLE_OPENMP GRANMIX_HAVE_OPENMP)
granmix_kokkos_backend(KOKKOS_ENABLE_CUDA GRANMIX_HAVE_CUDA)
message(STATUS "granmix: OpenMP backend ${GRANMIX_HAVE_OPENMP}, CUDA backend ${GRANMIX_HAVE_CUDA} (${GRANMIX_KOKKOS_CONFIG_H})")
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)

add_library(granmix_warnings INTERFACE)
target_compile_options(granmix_warnings INTERFACE -Wall -Wextra)
if(GRANMIX_SANITIZE)
  # float-cast-overflow is not part of GCC's "undefined" group: a double beyond the range of
  # the integer it is converted to (a cell index, a step count) is undefined behaviour too.
  target_compile_options(granmix_warnings INTERFACE -fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer
                                                    -fno-sanitize-recover=undefined,float-cast-overflow)
  target_link_options(granmix_warnings INTERFACE -fsanitize=address,undefined,float-cast-overflow)
endif()
# In the instrumented build the host files that parse input, orchestrate a run or write files
# (work once per input, row or snapshot, no loop over the particles per step) are compiled at
# -O0: under ASan+UBSan the optimiser was most of their compile time (CPU seconds, 2026-12-17:
# apps/granmix.cpp 47.6 at -O2 against 18.9, 31 such files 220 against 131), and their speed is
# not what the tests wait for. The kernels, the analysis, the bed's builders and the energy
# sums keep the build's level. Each folder names its files.
function(granmix_sanitized_at_O0)
  if(GRANMIX_SANITIZE)
    set_source_files_properties(${ARGN} PROPERTIES COMPILE_OPTIONS -O0)
  endif()
endfunction()

# In the CUDA build every file goes through Kokkos's nvcc_wrapper (the build's one C++
# compiler). Files without a kernel whose C++17 nvcc 11.8's front end does not parse (toml++,
# the scene key table's generic lambdas) go to the host compiler alone (nvcc_wrapper
# --host-only); each folder names its files.
function(granmix_host_only)
  if(GRANMIX_HAVE_CUDA)
    set_property(SOURCE ${ARGN} APPEND PROPERTY COMPILE_OPTIONS --host-only)
  endif()
endfunction()

add_subdirectory(src)
add_subdirectory(apps)
if(GRANMIX_ENABLE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRANMIX_ENABLE_PERF)
  add_subdirectory(perf)
endif()
