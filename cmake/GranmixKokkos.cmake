# Finds Kokkos and exposes it as the target granmix::kokkos.
# Works with a standalone Kokkos install (e.g. the OpenMP+Serial build made by .ci/setup) and
# with Debian's TriBITS-built libtrilinos-kokkos-dev, whose imported target points at a wrong
# include folder: there ${Kokkos_INCLUDE_DIRS} is added, which is right.
find_package(Kokkos REQUIRED)
add_library(granmix_kokkos INTERFACE)
add_library(granmix::kokkos ALIAS granmix_kokkos)
if(DEFINED Kokkos_PACKAGE_LIST)
  set(GRANMIX_KOKKOS_FLAVOUR "trilinos")
  target_include_directories(granmix_kokkos SYSTEM INTERFACE ${Kokkos_INCLUDE_DIRS})
  if(TARGET Kokkos::kokkos)
    target_link_libraries(granmix_kokkos INTERFACE Kokkos::kokkos)
  else()
    target_link_directories(granmix_kokkos INTERFACE ${Kokkos_LIBRARY_DIRS})
    target_link_libraries(granmix_kokkos INTERFACE ${Kokkos_LIBRARIES} ${CMAKE_DL_LIBS})
  endif()
else()
  set(GRANMIX_KOKKOS_FLAVOUR "standalone")
  target_link_libraries(granmix_kokkos INTERFACE Kokkos::kokkos)
endif()
message(STATUS "granmix: Kokkos ${Kokkos_VERSION} (${GRANMIX_KOKKOS_FLAVOUR}) devices: ${Kokkos_DEVICES}")
