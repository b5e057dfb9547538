// The engine driver and its explicit instantiations for every enabled backend.
#include <granmix/simulation.hpp>
#include <granmix/space_filling_curve.hpp>

#include <kernels/bar_force.hpp>
#include <kernels/bin_particles.hpp>
#include <kernels/build_neighbors.hpp>
#include <kernels/build_wall_list.hpp>
#include <kernels/compute_forces.hpp>
#include <kernels/gear_correct.hpp>
#include <kernels/gear_predict.hpp>
#include <kernels/in_order_step.hpp>
#include <kernels/max_overlap.hpp>
#include <kernels/permute_particles.hpp>
#include <kernels/remap_history.hpp>
#include <kernels/storage_disorder.hpp>
#include <kernels/verlet_step.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace granmix {

namespace {

//! A Gear state's acceleration and angular acceleration from its forces and torques.
template <class Store, class Forces>
struct DerivativesFromForces {
  Store s;
  Forces f, tq;
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    for (int d = 0; d < 3; ++d) {
      s.d2x(i, d) = f(i, d) / s.mass(i);
      s.d1w(i, d) = tq(i, d) / s.inertia(i);
    }
  }
};

//! row(i) = i: storage order kept.
template <class Rows>
struct IdentityRows {
  Rows row;
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const { row(i) = i; }
};

}  // namespace

template <class ExecSpace>
Simulation<ExecSpace>::Simulation(const EngineConfig& config, const HostParticles& initial, StartMode mode)
    : config_(config), in_order_groups_(in_order_groups_for(config, space_)) {
  if (!(config.dt > 0)) throw std::invalid_argument("granmix::Simulation: dt must be positive");
  if (!(config.skin >= 0)) throw std::invalid_argument("granmix::Simulation: skin must be non-negative");
  if (!(config.resort_disorder >= 0 && config.resort_disorder <= 1))
    throw std::invalid_argument("granmix::Simulation: resort_disorder must be in [0, 1]");
  const int n = initial.size();
  for (int i = 0; i < n; ++i) {
    if (!(initial.radius(i) > 0) || !(initial.mass(i) > 0) || !(initial.inertia(i) > 0))
      throw std::invalid_argument("granmix::Simulation: radius, mass and inertia must be positive");
    rmax_ = std::max(rmax_, initial.radius(i));
  }
  state_ = copy_store<mem>(initial);
  force_ = VecView<mem>("granmix::force", n);
  torque_ = VecView<mem>("granmix::torque", n);
  x_at_build_ = VecView<mem>("granmix::x_at_build", n);
  old_row_ = Kokkos::View<int*, mem>("granmix::old_row", n);
  guard_ = DeviceGuard<mem>::make(guard_limits(config));
  list_.skin = config.skin;
  set_dt(config.dt);
  rebuild(bar());
  if (mode == StartMode::fresh) prime();
}

template <class ExecSpace>
BarState Simulation<ExecSpace>::bar_for_step(real t) const {
  if (!bar_force_limited()) return bar_state(t);
  BarState b = drive_.bar(config_.bar);
  b.mark_faces_on(config_.planes);
  return b;
}

template <class ExecSpace>
real Simulation<ExecSpace>::bar_force_x() const {
  if (!config_.has_bar) return 0;
  if (bar_order_of_ != rebuilds_) {
    order_bar_candidates(space_, walls_, state_.gid, bar_order_);
    bar_order_of_ = rebuilds_;
  }
  return granmix::bar_force_x(space_, walls_, bar_order_);
}

template <class ExecSpace>
void Simulation<ExecSpace>::set_dt(real dt) {
  config_.dt = dt;
  const GearSecondOrder6 second = config_.gear == GearVariant::velocity_forces ? GearSecondOrder6::velocity_forces()
                                                                               : GearSecondOrder6::position_forces();
  gear_ = GearFactors::make(dt, second, GearFirstOrder6::standard());
  verlet_ = VerletFactors::make(dt);
}

template <class ExecSpace>
ForceParams Simulation<ExecSpace>::force_params(real t, real history_dt) const {
  ForceParams p;
  p.particle = config_.particle;
  p.wall = config_.wall;
  p.gravity = config_.gravity;
  p.dt = history_dt;
  p.planes = config_.planes;
  p.bar = bar_for_step(t);
  return p;
}

template <class ExecSpace>
template <class Normal>
void Simulation<ExecSpace>::evaluate_forces(real t, real history_dt) {
  compute_forces<ExecSpace, Normal>(space_, state_, list_, walls_, force_, torque_, guard_,
                                    force_params(t, history_dt));
}

template <class ExecSpace>
void Simulation<ExecSpace>::prime() {
  // Accelerations consistent with the initial state, without advancing the history (dt = 0).
  const real t = time();
  if (config_.law == NormalLaw::hooke)
    evaluate_forces<HookeNormal>(t, 0.0);
  else
    evaluate_forces<HertzNormal>(t, 0.0);
  Kokkos::parallel_for("granmix::Simulation::prime", Kokkos::RangePolicy<ExecSpace>(space_, 0, state_.size()),
                       DerivativesFromForces<decltype(state_), decltype(force_)>{state_, force_, torque_});
  space_.fence();
  if (bar_force_limited()) drive_.force_x = bar_force_x();
}

template <class ExecSpace>
void Simulation<ExecSpace>::rebuild(const BarState& bar) {
  const int n = state_.size();
  const CellGrid grid =
      CellGrid::covering(config_.grid_lo, config_.grid_hi, 2 * rmax_ + config_.skin, CellGrid::engine_max_cells(n));
  keep_history(space_, list_, carry_, n);
  const StorageOrder order = config_.storage_order;
  const bool curve = order == StorageOrder::morton || order == StorageOrder::hilbert;
  if (curve && (cell_rank_.extent(0) == 0 || grid.nx != cell_rank_grid_.nx || grid.ny != cell_rank_grid_.ny ||
                grid.nz != cell_rank_grid_.nz)) {
    const std::vector<int> ranks = cell_ranks(grid, order);
    cell_rank_ = Kokkos::View<int*, mem>("granmix::cell_rank", ranks.size());
    Kokkos::deep_copy(space_, cell_rank_,
                      Kokkos::View<const int*, Kokkos::HostSpace, Kokkos::MemoryTraits<Kokkos::Unmanaged>>(
                          ranks.data(), ranks.size()));
    space_.fence();
    cell_rank_grid_ = grid;
  }
  // Binned in the storage order's numbering of the cells (the sort's key), then, if the storage
  // is reordered or the key was a curve's, again by flat index for the neighbor search.
  bin_particles(space_, cells_, grid, state_.x, n,
                curve ? Kokkos::View<const int*, mem>(cell_rank_) : Kokkos::View<const int*, mem>());
  const bool sort =
      order != StorageOrder::kept &&
      (rebuilds_ == 0 || storage_disorder(space_, cells_.cell_of, n) > config_.resort_disorder * static_cast<real>(n));
  if (sort) {
    // cells_.particles is the permutation (new <- old).
    Kokkos::deep_copy(space_, old_row_, Kokkos::subview(cells_.particles, std::make_pair(0, n)));
    permute_particles(space_, state_, old_row_, permute_scratch_);
    ++sorts_;
  } else {
    Kokkos::parallel_for("granmix::Simulation::identity", Kokkos::RangePolicy<ExecSpace>(space_, 0, n),
                         IdentityRows<decltype(old_row_)>{old_row_});
  }
  if (sort || curve) bin_particles(space_, cells_, grid, state_.x, n);
  build_neighbors(space_, list_, cells_, state_.x, state_.radius, state_.mass, state_.gid, n);
  remap_history(space_, carry_, list_, old_row_, n);
  build_wall_list(space_, walls_, state_.x, state_.radius, config_.planes, bar, config_.has_bar, config_.skin, n);
  Kokkos::deep_copy(space_, x_at_build_, state_.x);
  if constexpr (in_order_capable) {
    if (in_order()) {
      space_.fence();
      renew_in_order_plan<mem, simd::width<simd::PackFor<ExecSpace>>>(in_order_, list_, walls_, n,
                                                                      kStepChunk<ExecSpace>, in_order_groups_);
    }
  }
  ++rebuilds_;
}

template <class ExecSpace>
void Simulation<ExecSpace>::rebuild_now() {
  rebuild(bar());
}

template <class ExecSpace>
bool Simulation<ExecSpace>::bar_left_list(const BarState& bar) const {
  if (!config_.has_bar) return false;
  const Vec3 moved = bar.lo - walls_.bar_lo_at_build;
  return norm2(moved) > 0.25 * config_.skin * config_.skin;  // (skin / 2)^2, as the particles
}

template <class ExecSpace>
template <class Normal>
void Simulation<ExecSpace>::advance_impl(std::int64_t n) {
  if (n <= 0) return;
  const real trigger = 0.25 * config_.skin * config_.skin;  // (skin / 2)^2
  // Between calls the state is at a whole step (Gear: corrected; Verlet: kicked); inside, the
  // last pass of each step also starts the next one (Gear: predicts; Verlet: kicks and drifts).
  const bool verlet = config_.scheme == TimeScheme::verlet;
  real max_disp2 =
      verlet ? verlet_start(space_, state_, x_at_build_, verlet_) : gear_predict(space_, state_, x_at_build_, gear_);
  const bool limited = bar_force_limited();
  for (std::int64_t k = 0; k < n; ++k) {
    const real t_next = static_cast<real>(step_ + 1) * config_.dt;
    // The drive decides from the last evaluation's force where the bar stands for this one.
    if (limited) drive_.step(config_.bar, t_next, bar_moving_, *config_.bar_max_force);
    const ForceParams params = force_params(t_next, config_.dt);
    if (config_.rebuild_every_step || max_disp2 > trigger || bar_left_list(params.bar)) rebuild(params.bar);
    const auto forces = force_gather<ExecSpace>(state_, list_, walls_, force_, torque_, params);
    const bool last = k + 1 == n;
    if (in_order()) {
      max_disp2 = in_order_advance<Normal>(params, forces, last);
    } else {
      // Two launches per step: the integrator's pass gathers each particle's force itself.
      all_contacts<ExecSpace, Normal>(space_, state_, list_, walls_, guard_, params);
      if (verlet) {
        if (!last)
          max_disp2 = verlet_finish_start(space_, state_, forces, x_at_build_, guard_, verlet_);
        else
          verlet_finish(space_, state_, forces, guard_, verlet_);
      } else {
        if (!last)
          max_disp2 = gear_correct_predict(space_, state_, forces, x_at_build_, guard_, gear_);
        else
          gear_correct(space_, state_, forces, guard_, gear_);
      }
    }
    if (limited) drive_.force_x = bar_force_x();
    ++step_;
  }
  space_.fence();
}

template <class ExecSpace>
template <class Normal, class Forces>
real Simulation<ExecSpace>::in_order_advance(const ForceParams& params, const Forces& forces, const bool last) {
  if constexpr (in_order_capable) {
    const int n = state_.size();
    const VecView<mem> x_built = last ? VecView<mem>() : x_at_build_;
    auto step = [&](const auto& finish) {
      return last ? in_order_step<ExecSpace, Normal, false>(space_, state_, list_, walls_, guard_, params, in_order_,
                                                            finish)
                  : in_order_step<ExecSpace, Normal, true>(space_, state_, list_, walls_, guard_, params, in_order_,
                                                           finish);
    };
    if (config_.scheme == TimeScheme::verlet)
      return step(VerletFinish<ExecSpace, Forces>{state_, forces, x_built, guard_, verlet_, n});
    return step(GearCorrect<ExecSpace, Forces>{state_, forces, x_built, guard_, gear_, n});
  } else {
    return 0;
  }
}

template <class ExecSpace>
void Simulation<ExecSpace>::advance(std::int64_t n) {
  if (config_.law == NormalLaw::hooke)
    advance_impl<HookeNormal>(n);
  else
    advance_impl<HertzNormal>(n);
  last_advance_ = n;
  check_errors();
}

template <class ExecSpace>
void Simulation<ExecSpace>::check_errors() {
  const GuardRecord record = guard_.read();
  if (record.flags == kErrorNone) return;
  real speed = 0;
  if (record.flags & kErrorSpeed) {
    const HostParticles h = host_state();
    for (int i = 0; i < h.size(); ++i)
      if (h.gid(i) == record.speed_id)
        speed = std::sqrt(h.v(i, 0) * h.v(i, 0) + h.v(i, 1) * h.v(i, 1) + h.v(i, 2) * h.v(i, 2));
  }
  // The next advance() starts from a clear record.
  guard_.clear();
  throw guard_error(record, config_, last_advance_, step_, time(), speed);
}

template <class ExecSpace>
HostParticles Simulation<ExecSpace>::host_state() const {
  space_.fence();
  return copy_store<Kokkos::HostSpace>(state_);
}

template <class ExecSpace>
PairHistory Simulation<ExecSpace>::export_history() const {
  auto start = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list_.row_start);
  auto pgid = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list_.partner_gid);
  auto hist = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list_.history);
  auto gid = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), state_.gid);
  PairHistory h;
  for (int i = 0; i < state_.size(); ++i) {
    for (int k = start(i); k < start(i + 1); ++k) {
      if (hist(k, 0) == 0 && hist(k, 1) == 0 && hist(k, 2) == 0) continue;
      h.owner.push_back(gid(i));
      h.partner.push_back(pgid(k));
      for (int d = 0; d < 3; ++d) h.delta.push_back(hist(k, d));
    }
  }
  return h;
}

template <class ExecSpace>
void Simulation<ExecSpace>::import_history(const PairHistory& h) {
  auto start = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list_.row_start);
  auto pgid = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list_.partner_gid);
  auto hist = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list_.history);
  auto gid = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), state_.gid);
  std::map<GlobalId, int> row_of;
  for (int i = 0; i < state_.size(); ++i) row_of[gid(i)] = i;
  for (std::size_t r = 0; r < h.owner.size(); ++r) {
    // The list keeps each contact with its smaller-id particle; a row seen from the other
    // side holds the negated displacement.
    const bool flip = h.owner[r] > h.partner[r];
    const auto it = row_of.find(flip ? h.partner[r] : h.owner[r]);
    if (it == row_of.end()) throw std::invalid_argument("granmix::import_history: unknown particle id");
    const GlobalId other = flip ? h.owner[r] : h.partner[r];
    const int i = it->second;
    int k = start(i);
    while (k < start(i + 1) && pgid(k) != other) ++k;
    if (k == start(i + 1))
      throw std::invalid_argument("granmix::import_history: contact partner not in the neighbor list");
    for (int d = 0; d < 3; ++d) hist(k, d) = flip ? -h.delta[3 * r + d] : h.delta[3 * r + d];
  }
  Kokkos::deep_copy(list_.history, hist);
}

template <class ExecSpace>
real Simulation<ExecSpace>::max_overlap_ratio() const {
  // The Max reduction starts from the lowest double: no contact at all means 0.
  return std::max(real(0), granmix::max_overlap_ratio(space_, state_, list_, config_.planes, config_.has_bar, bar()));
}

template class Simulation<Kokkos::Serial>;
#ifdef KOKKOS_ENABLE_OPENMP
template class Simulation<Kokkos::OpenMP>;
#endif
#ifdef KOKKOS_ENABLE_CUDA
template class Simulation<Kokkos::Cuda>;
#endif

}  // namespace granmix
