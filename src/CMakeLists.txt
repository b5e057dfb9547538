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
if(GRANMIX_SANITIZE)
  # The step loop's kernels (instantiated here) without ASan's use-after-scope markers: GCC
  # keeps every temporary that is marked (the SIMD packs, masks and empty tags bound to const&
  # in the inlined pack arithmetic) in its own poisoned stack slot, so the Gear corrector's
  # chunk function had a 40 KB frame poisoned and unpoisoned for every 8 particles. Measured
  # (2026-12-17, 300-particle collapse, ASan+UBSan -O2 -g1): 828 us/step with the markers,
  # 124 us/step without; heap and stack overflows, use after free and after return and UBSan
  # stay checked here, and use-after-scope everywhere else.
  set_source_files_properties(simulation.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize-address-use-after-scope)
endif()

foreach(part scene io driver analysis study)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
