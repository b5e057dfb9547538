#pragma once
//! The host-side engine driver: owns the device state and runs the step loop
//!   [bin -> sort -> neighbor list -> remap history -> wall candidates] -> contacts (particle
//!   pairs and walls, one launch) -> gather + correct + predict (+ skin check, one launch);
//!   with velocity Verlet the last launch is gather + kick (+ the next kick and drift).
//! A force-limited bar (EngineConfig::bar_max_force) adds, per step, the bar drive's decision
//! before the forces (bar_drive.hpp) and the bar's force after them (kernels/bar_force.hpp).
//! The contact law is a compile-time parameter of the step loop; the runtime choice is
//! dispatched once per advance() call, outside the loop.
#include <granmix/bar_drive.hpp>
#include <granmix/cell_list.hpp>
#include <granmix/engine_config.hpp>
#include <granmix/force_params.hpp>
#include <granmix/gear.hpp>
#include <granmix/guard.hpp>
#include <granmix/in_order_plan.hpp>
#include <granmix/neighbor_list.hpp>
#include <granmix/pair_history.hpp>
#include <granmix/particles.hpp>
#include <granmix/start_mode.hpp>
#include <granmix/verlet.hpp>
#include <granmix/wall_list.hpp>
#include <granmix/walls.hpp>

#include <cstdint>

namespace granmix {

template <class ExecSpace>
class Simulation {
 public:
  using mem = typename ExecSpace::memory_space;

  //! A resumed run also needs its pair history back (import_history), its clock
  //! (reset_clock(step)) and its bar's motion flag and drive (set_bar_moving, set_bar_drive).
  Simulation(const EngineConfig& config, const HostParticles& initial, StartMode mode = StartMode::fresh);

  //! Runs n steps. Throws EngineError if the stability guard tripped (guard.hpp).
  void advance(std::int64_t n);

  std::int64_t step_count() const { return step_; }
  real time() const { return static_cast<real>(step_) * config_.dt; }
  //! Restarts the clock at t = 0 (after settling) and starts or stops the bar.
  void reset_clock(std::int64_t step = 0) { step_ = step; }
  void set_bar_moving(bool moving) { bar_moving_ = moving; }
  bool bar_moving() const { return bar_moving_; }
  //! The bar where the schedule puts it at time t (the rigid drive's bar).
  BarState bar_state(real t) const {
    BarState b = config_.bar.at(t, bar_moving_);
    b.mark_faces_on(config_.planes);
    return b;
  }
  //! The bar where the forces of the current step saw it: the schedule's with the rigid
  //! drive, the drive's own with a force limit.
  BarState bar() const { return bar_for_step(time()); }
  bool bar_force_limited() const { return config_.has_bar && config_.bar_max_force.has_value(); }
  //! The force-limited drive's state (offset 0 and no stalls with the rigid drive).
  const BarDrive& bar_drive() const { return drive_; }
  //! Resumes the drive of a checkpointed run (with StartMode::resume).
  void set_bar_drive(const BarDrive& d) { drive_ = d; }
  //! The x-force [N] the particles exerted on the bar at the last force evaluation (0 without
  //! a bar), summed in increasing particle id.
  real bar_force_x() const;

  const EngineConfig& config() const { return config_; }
  //! Changes dt (the derivatives are unscaled, so the state stays valid).
  void set_dt(real dt);

  //! Deep copy of the whole state to the host, in storage order.
  HostParticles host_state() const;
  //! Device state (storage order changes at rebuilds).
  const ParticleStore<mem>& device_state() const { return state_; }

  PairHistory export_history() const;
  //! Sets the history of contacts listed in h (by owner and partner gid); others keep theirs.
  void import_history(const PairHistory& h);

  //! Largest overlap over reduced radius among particle pairs and walls, at the current state.
  real max_overlap_ratio() const;

  std::int64_t rebuild_count() const { return rebuilds_; }
  //! List builds that reordered the storage.
  std::int64_t sort_count() const { return sorts_; }
  //! The current neighbor list (tests and benchmarks run kernels on it).
  const NeighborList<mem>& neighbor_list() const { return list_; }
  //! The current wall and bar candidates.
  const WallList<mem>& wall_list() const { return walls_; }
  //! Contacts in the neighbor list (pairs within the cutoff) and the allocated capacity.
  int neighbor_contacts() const { return list_.contacts; }
  int neighbor_capacity() const { return list_.capacity; }

  //! Forces the next step to rebuild the neighbor list (e.g. after a state change).
  void rebuild_now();

 private:
  template <class Normal>
  void advance_impl(std::int64_t n);
  //! The CPU backends keep their data where the host reads it: the in-order step's plan is made there.
  static constexpr bool in_order_capable = Kokkos::SpaceAccessibility<Kokkos::HostSpace, mem>::accessible;
  //! The in-order step's groups, 0 for the two launches: by default one per thread on more than
  //! one thread; a given group count (tests, benchmarks) on any. Fixed at construction.
  static int in_order_groups_for(const EngineConfig& config, const ExecSpace& space) {
    if (!in_order_capable || !config.in_order_step) return 0;
    if (config.in_order_groups > 0) return config.in_order_groups;
    const int threads = static_cast<int>(space.concurrency());
    return threads > 1 ? threads : 0;
  }
  bool in_order() const { return in_order_groups_ > 0; }
  //! One step's contacts and finish by the in-order step; returns what the finish reduces.
  template <class Normal, class Forces>
  real in_order_advance(const ForceParams& params, const Forces& forces, bool last);
  template <class Normal>
  void evaluate_forces(real t, real history_dt);
  //! Rebuilds the neighbor list and the wall candidates (bar: the bar where the next forces see it).
  void rebuild(const BarState& bar);
  //! Whether the bar has moved half the skin since the wall candidates were built.
  bool bar_left_list(const BarState& bar) const;
  void prime();
  void check_errors();
  BarState bar_for_step(real t) const;
  ForceParams force_params(real t, real history_dt) const;

  EngineConfig config_;
  ExecSpace space_;
  ParticleStore<mem> state_;
  NeighborList<mem> list_;
  HistoryCarry<mem> carry_;  //!< the old list's rows and histories during a rebuild
  CellList<mem> cells_;
  VecView<mem> force_, torque_, x_at_build_;
  Kokkos::View<int*, mem> old_row_;
  Kokkos::View<real*, mem> permute_scratch_;  //!< the sort's buffer, kept between rebuilds
  Kokkos::View<int*, mem> cell_rank_;         //!< each cell's rank along the storage curve (curves only)
  CellGrid cell_rank_grid_{};                 //!< the grid cell_rank_ was made for
  WallList<mem> walls_;
  InOrderPlan<mem> in_order_;               //!< the in-order step's schedule for the current lists (CPU backends)
  int in_order_groups_ = 0;                 //!< in_order_groups_for(config_, space_)
  mutable BarOrder<mem> bar_order_;         //!< the bar's candidates by gid, made on demand
  mutable std::int64_t bar_order_of_ = -1;  //!< the list build (rebuild count) bar_order_ was made for
  BarDrive drive_;
  DeviceGuard<mem> guard_;
  GearFactors gear_;
  VerletFactors verlet_;
  real rmax_ = 0;
  std::int64_t step_ = 0;
  std::int64_t rebuilds_ = 0;
  std::int64_t sorts_ = 0;
  bool bar_moving_ = false;
  std::int64_t last_advance_ = 0;
};

}  // namespace granmix
