// The particle store's whole-store operations (particles.hpp), compiled once for the memory
// spaces of the enabled backends.
#include <granmix/particles.hpp>

#include <type_traits>

namespace granmix {

template <class MemSpace>
void ParticleStore<MemSpace>::resize(int n) {
  for_each_field([n](const std::string& name, auto& view) {
    using V = std::decay_t<decltype(view)>;
    if (view.data() == nullptr && view.extent(0) == 0) {
      view = V(Kokkos::view_alloc(std::string("granmix::particles::") + name), n);
    } else {
      Kokkos::resize(view, n);
    }
  });
}

template <class DstSpace, class SrcSpace>
ParticleStore<DstSpace> copy_store(const ParticleStore<SrcSpace>& src) {
  ParticleStore<DstSpace> dst(src.size());
  auto dst_fields = [&dst](auto&& g) { dst.for_each_field(g); };
  // Pair the two field lists up by walking them in the same order.
  int index = 0;
  src.for_each_field([&](const std::string&, const auto& sview) {
    int k = 0;
    dst_fields([&](const std::string&, auto& dview) {
      using S = std::decay_t<decltype(sview)>;
      using D = std::decay_t<decltype(dview)>;
      if constexpr (std::is_same_v<typename S::data_type, typename D::data_type>) {
        if (k == index) Kokkos::deep_copy(dview, sview);
      }
      ++k;
    });
    ++index;
  });
  return dst;
}

// The CPU backends (Serial, OpenMP) keep their data in HostSpace, CUDA in CudaSpace. A backend
// with a memory space of its own adds the store and both copy directions for it here.
template struct ParticleStore<Kokkos::HostSpace>;
template ParticleStore<Kokkos::HostSpace> copy_store<Kokkos::HostSpace, Kokkos::HostSpace>(
    const ParticleStore<Kokkos::HostSpace>&);
#ifdef KOKKOS_ENABLE_CUDA
template struct ParticleStore<Kokkos::CudaSpace>;
template ParticleStore<Kokkos::CudaSpace> copy_store<Kokkos::CudaSpace, Kokkos::HostSpace>(
    const ParticleStore<Kokkos::HostSpace>&);
template ParticleStore<Kokkos::HostSpace> copy_store<Kokkos::HostSpace, Kokkos::CudaSpace>(
    const ParticleStore<Kokkos::CudaSpace>&);
template ParticleStore<Kokkos::CudaSpace> copy_store<Kokkos::CudaSpace, Kokkos::CudaSpace>(
    const ParticleStore<Kokkos::CudaSpace>&);
#endif
static_assert(std::is_same_v<Kokkos::DefaultExecutionSpace::memory_space, Kokkos::HostSpace>
#ifdef KOKKOS_ENABLE_CUDA
                  || std::is_same_v<Kokkos::DefaultExecutionSpace::memory_space, Kokkos::CudaSpace>
#endif
              ,
              "the particle store is instantiated for HostSpace and CudaSpace only (src/particles.cpp)");

void set_sphere_properties(HostParticles& s, real density) {
  const real pi = 3.14159265358979323846;
  for (int i = 0; i < s.size(); ++i) {
    const real r = s.radius(i);
    s.mass(i) = density * (4.0 / 3.0) * pi * r * r * r;
    s.inertia(i) = 0.4 * s.mass(i) * r * r;
  }
}

}  // namespace granmix
