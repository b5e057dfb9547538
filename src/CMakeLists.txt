add_library(granmix_core simulation.cpp particles.cpp)
target_include_directories(granmix_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(granmix_core PUBLIC granmix::kokkos PRIVATE granmix_warnings)
# Bitwise reproducibility across backends relies on no fused multiply-add contraction.
# (Vectorized and scalar code then round identically, whatever -march gives.)
target_compile_options(granmix_core PUBLIC -ffp-contract=off)
# sqrt without the errno branch: the same results, no library fallback in the hot loop.
target_compile_options(granmix_core PUBLIC -fno-math-errno)
if(GRANMIX_NATIVE)
  target_compile_options(granmix_core PUBLIC -march=native)
endif()

foreach(part scene io driver analysis study)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
