#pragma once
//! The stability guard (README.md, "Stability guard and exit codes"): the limits the kernels
//! check at every step, the device record where they note a trip, and the error the engine
//! raises from it at the end of an advance() call (the CLI exits with 3). The guard's
//! host-side rule, the jump of the bed's kinetic energy between two /timeseries rows, belongs
//! to the run driver (src/driver/energy_jump.hpp), which raises the same error.
//!
//! "Off". EngineConfig's guard_overlap and guard_speed, like the scene's [guard] keys, are
//! off when they are not positive (0 by convention). guard_limits() is the one place that
//! reads them: it turns an off limit into kGuardOff, the only "off" the kernels see. It is a
//! plain bound, not a flag: the kernels compare against it as against any limit, so an off
//! check costs what an on check costs and takes no branch of its own.
#include <granmix/types.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>

namespace granmix {

struct EngineConfig;

//! The bound of a check that is off: no overlap ratio of a finite state reaches it. As a
//! squared speed it is 1e150 m/s, far past any state that has not already blown up.
constexpr real kGuardOff = 1e300;

//! The bits of EngineError::flags. The kernels raise the device checks' bits in
//! DeviceGuard::flags; kErrorEnergyJump is the host rule's (energy_jump.hpp) and is never
//! raised on the device.
enum ErrorFlag : int {
  kErrorNone = 0,
  kErrorNonFinite = 2,    //!< NaN or Inf in a position, velocity or spin
  kErrorOutside = 4,      //!< a particle left the guard box (binning region and margin)
  kErrorOverlap = 8,      //!< an overlap above the guard fraction of the reduced radius
  kErrorSpeed = 16,       //!< a particle faster than the guard's speed limit
  kErrorEnergyJump = 32,  //!< host side: the bed's kinetic energy jumped between two rows
};

//! What the kernels compare against: values, copied into each functor with the DeviceGuard.
struct GuardLimits {
  real pair_overlap = kGuardOff;  //!< overlap / reduced radius of a particle contact that trips
  real body_overlap = kGuardOff;  //!< overlap / radius of a wall or bar contact that trips
  real speed_sq = kGuardOff;      //!< |v|^2 [m^2/s^2] after an integrator pass that trips
  //! A position outside this box after an integrator pass trips (the binning region widened
  //! by EngineConfig::guard_margin; the default takes every finite position).
  Vec3 lo{-kGuardOff, -kGuardOff, -kGuardOff}, hi{kGuardOff, kGuardOff, kGuardOff};
};

//! Whether a limit of EngineConfig is on: a positive one is.
inline bool guard_limit_on(real limit) { return limit > 0; }

//! The wall and bar overlap limit that goes with a particle contact limit: at most 1 of the
//! radius, where the centre reaches the plane or the bar's face and the particle is on its
//! way through; off with it.
inline real body_overlap_limit(real pair_limit) {
  return guard_limit_on(pair_limit) ? (pair_limit < 1.0 ? pair_limit : 1.0) : kGuardOff;
}

//! The limits of an engine configuration (src/guard.cpp).
GuardLimits guard_limits(const EngineConfig& config);

//! A device record read back on the host (DeviceGuard::read).
struct GuardRecord {
  int flags = kErrorNone;
  GlobalId nonfinite_id = -1, outside_id = -1, overlap_id = -1, speed_id = -1;
  real worst_overlap = 0;  //!< largest overlap / reduced radius seen while tripped
};

//! The guard as the kernels see it: its limits and the record they write on a trip. The
//! record keeps, per kind, the largest offending particle id (a max is order-independent, so
//! the report is deterministic). The checks run on each kernel's rare path: the hot path only
//! compares, and records nothing.
template <class MemSpace>
struct DeviceGuard {
  GuardLimits limits;
  Kokkos::View<int, MemSpace> flags;                //!< ErrorFlag bits
  Kokkos::View<GlobalId[3], MemSpace> offender;     //!< [0] non-finite, [1] outside, [2] overlap; -1 none
  Kokkos::View<real, MemSpace> worst_overlap;       //!< largest h / r_eff seen while tripped
  Kokkos::View<GlobalId, MemSpace> speed_offender;  //!< largest id faster than the speed limit; -1 none

  //! A guard with these limits and a clear record (host).
  static DeviceGuard make(const GuardLimits& limits) {
    DeviceGuard g;
    g.limits = limits;
    g.flags = Kokkos::View<int, MemSpace>("granmix::guard::flags");
    g.offender = Kokkos::View<GlobalId[3], MemSpace>("granmix::guard::offender");
    g.worst_overlap = Kokkos::View<real, MemSpace>("granmix::guard::worst_overlap");
    g.speed_offender = Kokkos::View<GlobalId, MemSpace>("granmix::guard::speed_offender");
    g.clear();
    return g;
  }

  //! Clears the record (host).
  void clear() const {
    Kokkos::deep_copy(flags, 0);
    Kokkos::deep_copy(offender, GlobalId(-1));
    Kokkos::deep_copy(speed_offender, GlobalId(-1));
    Kokkos::deep_copy(worst_overlap, 0.0);
  }

  //! The record on the host; only its flags when nothing tripped (one copy per check).
  GuardRecord read() const {
    GuardRecord r;
    Kokkos::deep_copy(r.flags, flags);
    if (r.flags == kErrorNone) return r;
    auto ids = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), offender);
    r.nonfinite_id = ids(0);
    r.outside_id = ids(1);
    r.overlap_id = ids(2);
    Kokkos::deep_copy(r.worst_overlap, worst_overlap);
    Kokkos::deep_copy(r.speed_id, speed_offender);
    return r;
  }

  //! Records an overlap h beyond limit * radius (the rare path of the force kernels; the
  //! division only happens there).
  KOKKOS_INLINE_FUNCTION void check_overlap(const GlobalId id, const real h, const real radius,
                                            const real limit) const {
    if (h > limit * radius) {
      Kokkos::atomic_fetch_or(&flags(), static_cast<int>(kErrorOverlap));
      Kokkos::atomic_fetch_max(&offender(2), id);
      Kokkos::atomic_fetch_max(&worst_overlap(), h / radius);
    }
  }
  //! Records particle id with a non-finite position, velocity or spin.
  KOKKOS_INLINE_FUNCTION void record_nonfinite(const GlobalId id) const {
    Kokkos::atomic_fetch_or(&flags(), static_cast<int>(kErrorNonFinite));
    Kokkos::atomic_fetch_max(&offender(0), id);
  }
  //! Records particle id outside the box.
  KOKKOS_INLINE_FUNCTION void record_outside(const GlobalId id) const {
    Kokkos::atomic_fetch_or(&flags(), static_cast<int>(kErrorOutside));
    Kokkos::atomic_fetch_max(&offender(1), id);
  }
  //! Records particle id faster than the limit.
  KOKKOS_INLINE_FUNCTION void record_speed(const GlobalId id) const {
    Kokkos::atomic_fetch_or(&flags(), static_cast<int>(kErrorSpeed));
    Kokkos::atomic_fetch_max(&speed_offender(), id);
  }
};

//! The error of a tripped guard: the flag bits and the largest offending ids.
struct EngineError : std::runtime_error {
  int flags;
  GlobalId nonfinite_id = -1, outside_id = -1, overlap_id = -1, speed_id = -1;
  real worst_overlap = 0;  //!< largest overlap / reduced radius seen (overlap trips)
  real speed = 0;          //!< speed of speed_id at the end of the advance [m/s] (speed trips)
  std::int64_t step = 0;   //!< the step count when the error was raised
  real time = 0, dt = 0;   //!< [s]
  real suggested_dt = 0;
  EngineError(const std::string& what, int f) : std::runtime_error(what), flags(f) {}
};

//! The error of a device record that tripped within the `steps` steps before step `step`
//! (time t [s]) of an engine with this configuration; speed is speed_id's [m/s] (speed trips).
//! The message names each check that tripped, its particle and its limit as the configuration
//! gives it, and suggests half of dt (src/guard.cpp).
EngineError guard_error(const GuardRecord& record, const EngineConfig& config, std::int64_t steps, std::int64_t step,
                        real t, real speed);

}  // namespace granmix
