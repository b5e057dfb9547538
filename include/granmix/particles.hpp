#pragma once
//! Structure-of-arrays particle store. Every whole-system operation (resize, permute,
//! copy to host, checkpoint) walks the single field list in for_each_field, so adding a
//! field is one line there.
#include <granmix/types.hpp>

#include <string>

namespace granmix {

//! Slots of per-particle wall history: the six box planes, then the stirrer bar.
constexpr int kPlaneSlots = 6;
constexpr int kBarSlot = kPlaneSlots;
constexpr int kWallSlots = kPlaneSlots + 1;

// One particle's slots are contiguous: the force gather reads them all for each particle.
template <class MemSpace>
using WallHistoryView = Kokkos::View<real* [kWallSlots][3], Kokkos::LayoutRight, MemSpace>;

template <class MemSpace>
struct ParticleStore {
  using memory_space = MemSpace;

  // Gear-6 translational state: position and its first five time derivatives (unscaled).
  VecView<MemSpace> x, v, d2x, d3x, d4x, d5x;
  // Gear-6 rotational state: angular velocity and its first five time derivatives.
  VecView<MemSpace> w, d1w, d2w, d3w, d4w, d5w;
  ScalarView<MemSpace> radius, mass, inertia;
  GidView<MemSpace> gid;
  WallHistoryView<MemSpace> wall_history;  //!< tangential displacement per wall slot

  //! Calls f(name, view) for every field, in a fixed order.
  template <class F>
  void for_each_field(F&& f) {
    f("x", x);
    f("v", v);
    f("d2x", d2x);
    f("d3x", d3x);
    f("d4x", d4x);
    f("d5x", d5x);
    f("w", w);
    f("d1w", d1w);
    f("d2w", d2w);
    f("d3w", d3w);
    f("d4w", d4w);
    f("d5w", d5w);
    f("radius", radius);
    f("mass", mass);
    f("inertia", inertia);
    f("gid", gid);
    f("wall_history", wall_history);
  }
  template <class F>
  void for_each_field(F&& f) const {
    const_cast<ParticleStore*>(this)->for_each_field(f);
  }

  ParticleStore() = default;
  explicit ParticleStore(int n) { resize(n); }

  int size() const { return static_cast<int>(x.extent(0)); }

  //! Resizes every field, keeping the leading min(old, new) entries. Defined, with copy_store,
  //! in src/particles.cpp for the memory spaces of the enabled backends: Kokkos::resize and
  //! deep_copy instantiate Kokkos's copy kernels for every rank and layout (600 KB of code in
  //! an instrumented object), which every file that makes a store would otherwise compile again.
  void resize(int n);
};

//! Deep copy of a store into another memory space (a new allocation, never an alias).
template <class DstSpace, class SrcSpace>
ParticleStore<DstSpace> copy_store(const ParticleStore<SrcSpace>& src);

//! The host copy of the particles: initial states, beds, snapshots and checkpoints.
using HostParticles = ParticleStore<Kokkos::HostSpace>;

//! Mass and moment of inertia of solid spheres from radius and density (fills mass, inertia).
void set_sphere_properties(HostParticles& s, real density);

}  // namespace granmix
