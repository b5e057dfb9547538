#pragma once
//! Reorders every particle field by a permutation (spatial sort for locality): new index i
//! takes the particle stored at old index perm(i). Walks the store's single field list. A
//! field is a row of m values per particle (rank 1, or LayoutRight: a particle's values are
//! contiguous); it is permuted in blocks of up to kPermuteBlock values per particle through
//! one scratch buffer that the caller keeps and back into the field's own allocation, so a
//! rebuild allocates nothing, every field keeps its address, and the buffer costs 3 values per
//! particle rather than the largest field.
#include <granmix/particles.hpp>

#include <algorithm>
#include <type_traits>

namespace granmix {

constexpr int kPermuteBlock = 3;

template <class ExecSpace, class V>
void permute_view(const ExecSpace& space, V& view, const Kokkos::View<int*, typename ExecSpace::memory_space>& perm,
                  const Kokkos::View<real*, typename ExecSpace::memory_space>& scratch) {
  static_assert(V::rank == 1 || std::is_same_v<typename V::array_layout, Kokkos::LayoutRight>,
                "a particle's values are contiguous");
  using T = typename V::value_type;
  static_assert(sizeof(T) == sizeof(real), "particle fields hold 8-byte values");
  const int n = static_cast<int>(view.extent(0));
  if (n == 0) return;
  const int m = static_cast<int>(view.size() / view.extent(0));
  T* const data = view.data();
  T* const tmp = reinterpret_cast<T*>(scratch.data());
  for (int a0 = 0; a0 < m; a0 += kPermuteBlock) {
    const int w = std::min(kPermuteBlock, m - a0);
    Kokkos::parallel_for(
        "granmix::PermuteParticles", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(const int i) {
          for (int c = 0; c < w; ++c)
            tmp[static_cast<std::size_t>(i) * w + c] = data[static_cast<std::size_t>(perm(i)) * m + a0 + c];
        });
    Kokkos::parallel_for(
        "granmix::PermuteParticles::back", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(const int i) {
          for (int c = 0; c < w; ++c)
            data[static_cast<std::size_t>(i) * m + a0 + c] = tmp[static_cast<std::size_t>(i) * w + c];
        });
  }
}

//! Permutes every field of s; `scratch` is the caller's buffer, grown here when too small.
template <class ExecSpace>
void permute_particles(const ExecSpace& space, ParticleStore<typename ExecSpace::memory_space>& s,
                       const Kokkos::View<int*, typename ExecSpace::memory_space>& perm,
                       Kokkos::View<real*, typename ExecSpace::memory_space>& scratch) {
  const std::size_t values = static_cast<std::size_t>(s.size()) * kPermuteBlock;
  if (scratch.extent(0) < values)
    scratch = Kokkos::View<real*, typename ExecSpace::memory_space>(
        Kokkos::view_alloc(Kokkos::WithoutInitializing, "granmix::permute_scratch"), values);
  s.for_each_field([&](const std::string&, auto& view) { permute_view(space, view, perm, scratch); });
}

//! The same with a scratch buffer of its own (tests, benchmarks).
template <class ExecSpace>
void permute_particles(const ExecSpace& space, ParticleStore<typename ExecSpace::memory_space>& s,
                       const Kokkos::View<int*, typename ExecSpace::memory_space>& perm) {
  Kokkos::View<real*, typename ExecSpace::memory_space> scratch;
  permute_particles(space, s, perm, scratch);
}

}  // namespace granmix
