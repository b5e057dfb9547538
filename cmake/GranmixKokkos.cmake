# Finds Kokkos and exposes it as the target granmix::kokkos.
# Works with a standalone Kokkos install (Kokkos::kokkos, e.g. the OpenMP+Serial build made by
# .ci/setup) and with Debian's TriBITS-built libtrilinos-kokkos-dev, whose imported targets
# point at a wrong include folder: there ${Kokkos_INCLUDE_DIRS} and ${Kokkos_LIBRARIES} are used.
find_package(Kokkos REQUIRED)
add_library(granmix_kokkos INTERFACE)
add_library(granmix::kokkos ALIAS granmix_kokkos)
if(TARGET Kokkos::kokkos)
  target_link_libraries(granmix_kokkos INTERFACE Kokkos::kokkos)
  set(GRANMIX_KOKKOS_FLAVOUR "standalone")
else()
  target_include_directories(granmix_kokkos SYSTEM INTERFACE ${Kokkos_INCLUDE_DIRS})
  target_link_directories(granmix_kokkos INTERFACE ${Kokkos_LIBRARY_DIRS})
  target_link_libraries(granmix_kokkos INTERFACE ${Kokkos_LIBRARIES} ${CMAKE_DL_LIBS})
  set(GRANMIX_KOKKOS_FLAVOUR "tribits")
endif()
message(STATUS "granmix: Kokkos ${Kokkos_VERSION} (${GRANMIX_KOKKOS_FLAVOUR}) devices: ${Kokkos_DEVICES}")
