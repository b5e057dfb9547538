#pragma once
//! Reorders every particle field by a permutation (spatial sort for locality): new index i
//! takes the particle stored at old index perm(i). Walks the store's single field list. Each
//! field is permuted into one scratch buffer that the caller keeps (grown only when a field
//! outgrows it) and copied back into the field's own allocation, so a rebuild allocates
//! nothing and every field keeps its address.
#include <granmix/particles.hpp>

namespace granmix {

//! Bytes of scratch a permutation of the fields needs: the largest field.
template <class Mem>
std::size_t permute_scratch_bytes(const ParticleStore<Mem>& s) {
  std::size_t bytes = 0;
  s.for_each_field([&bytes](const std::string&, const auto& view) {
    using V = std::decay_t<decltype(view)>;
    bytes = std::max(bytes, view.size() * sizeof(typename V::value_type));
  });
  return bytes;
}

template <class ExecSpace, class V>
void permute_view(const ExecSpace& space, V& view, const Kokkos::View<int*, typename ExecSpace::memory_space>& perm,
                  const Kokkos::View<char*, typename ExecSpace::memory_space>& scratch) {
  using T = typename V::value_type;
  const int n = static_cast<int>(view.extent(0));
  // An unmanaged view of the same type over the scratch memory (Kokkos aligns allocations for
  // any scalar type).
  const V out(reinterpret_cast<T*>(scratch.data()), view.layout());
  const V in = view;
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
  Kokkos::deep_copy(space, view, out);
}

//! Permutes every field of s; `scratch` is the caller's buffer, grown here when too small.
template <class ExecSpace>
void permute_particles(const ExecSpace& space, ParticleStore<typename ExecSpace::memory_space>& s,
                       const Kokkos::View<int*, typename ExecSpace::memory_space>& perm,
                       Kokkos::View<char*, typename ExecSpace::memory_space>& scratch) {
  const std::size_t bytes = permute_scratch_bytes(s);
  if (scratch.extent(0) < bytes)
    scratch = Kokkos::View<char*, typename ExecSpace::memory_space>(
        Kokkos::view_alloc(Kokkos::WithoutInitializing, "granmix::permute_scratch"), bytes);
  s.for_each_field([&](const std::string&, auto& view) { permute_view(space, view, perm, scratch); });
}

//! The same with a scratch buffer of its own (tests, benchmarks).
template <class ExecSpace>
void permute_particles(const ExecSpace& space, ParticleStore<typename ExecSpace::memory_space>& s,
                       const Kokkos::View<int*, typename ExecSpace::memory_space>& perm) {
  Kokkos::View<char*, typename ExecSpace::memory_space> scratch;
  permute_particles(space, s, perm, scratch);
}

}  // namespace granmix
