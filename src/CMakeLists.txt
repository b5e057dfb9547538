add_library(granmix_core simulation.cpp)
target_include_directories(granmix_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(granmix_core PUBLIC granmix::kokkos PRIVATE granmix_warnings)
# Bitwise reproducibility across backends relies on no fused multiply-add contraction.
target_compile_options(granmix_core PUBLIC -ffp-contract=off)

foreach(part scene io)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
