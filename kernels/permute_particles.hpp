#pragma once
//! Reorders every particle field by a permutation (spatial sort for locality): new index i
//! takes the particle stored at old index perm(i). Walks the store's single field list.
#include <granmix/particles.hpp>

namespace granmix {

template <class ExecSpace, class V>
void permute_view(const ExecSpace& space, V& view, const Kokkos::View<int*, typename ExecSpace::memory_space>& perm) {
  V out(Kokkos::view_alloc(Kokkos::WithoutInitializing, view.label()), view.layout());
  const V in = view;
  const int n = static_cast<int>(view.extent(0));
  if constexpr (V::rank == 1) {
    Kokkos::parallel_for("granmix::PermuteParticles", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
                         KOKKOS_LAMBDA(const int i) { out(i) = in(perm(i)); });
  } else if constexpr (V::rank == 2) {
    const int m = static_cast<int>(view.extent(1));
    Kokkos::parallel_for(
        "granmix::PermuteParticles", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(const int i) {
          for (int a = 0; a < m; ++a) out(i, a) = in(perm(i), a);
        });
  } else {
    static_assert(V::rank == 3, "particle fields have rank 1 to 3");
    const int m = static_cast<int>(view.extent(1)), l = static_cast<int>(view.extent(2));
    Kokkos::parallel_for(
        "granmix::PermuteParticles", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(const int i) {
          for (int a = 0; a < m; ++a)
            for (int b = 0; b < l; ++b) out(i, a, b) = in(perm(i), a, b);
        });
  }
  view = out;
}

template <class ExecSpace>
void permute_particles(const ExecSpace& space, ParticleStore<typename ExecSpace::memory_space>& s,
                       const Kokkos::View<int*, typename ExecSpace::memory_space>& perm) {
  s.for_each_field([&](const std::string&, auto& view) { permute_view(space, view, perm); });
}

}  // namespace granmix
