# The kernels (kernels/, headers only) are included as <kernels/name.hpp>: the project root is
# their include root, given to the engine and to the kernel tests and benchmarks that run them.
add_library(granmix_kernels INTERFACE)
target_include_directories(granmix_kernels INTERFACE ${PROJECT_SOURCE_DIR})

add_library(granmix_core simulation.cpp particles.cpp guard.cpp)
target_include_directories(granmix_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(granmix_core PUBLIC granmix::kokkos PRIVATE granmix_kernels granmix_warnings)
# Bitwise reproducibility across backends relies on no fused multiply-add contraction.
# (Vectorized and scalar code then round identically, whatever -march gives.)
target_compile_options(granmix_core PUBLIC -ffp-contract=off)
# The same on the GPU of a CUDA build: nvcc fuses by default; --fmad=false keeps a * b + c two
# roundings, and nvcc's defaults (IEEE division and square root, denormals kept) stay.
if(GRANMIX_HAVE_CUDA)
  target_compile_options(granmix_core PUBLIC --fmad=false)
endif()
# sqrt without the errno branch: the same results, no library fallback in the hot loop.
target_compile_options(granmix_core PUBLIC -fno-math-errno)
if(GRANMIX_NATIVE)
  target_compile_options(granmix_core PUBLIC -march=native)
endif()
if(GRANMIX_SANITIZE)
  # The step loop's kernels (instantiated here) without ASan's use-after-scope markers: GCC
  # keeps every marked temporary (the SIMD packs, masks and tags bound to const& in the
  # inlined pack arithmetic) in its own poisoned stack slot, so the Gear corrector's function
  # for a chunk of 8 particles had a 40 KB frame to poison and unpoison per call. Measured
  # (2026-12-17, a 300-particle bed, ASan+UBSan -O2 -g1): 828 us/step with the markers, 124
  # without. The rest of ASan and UBSan stays; the numbers and what else was tried: .ci/sanitize.
  set_source_files_properties(simulation.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize-address-use-after-scope)
endif()

foreach(part scene io driver analysis study)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
