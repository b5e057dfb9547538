#pragma once
//! The step's two passes, the contacts and the integrator's finish (Gear's corrector with the
//! next predictor, or Verlet's last kick with the next drift, each gathering its forces), in
//! storage order on CPU threads: each thread takes one contiguous group of particles, computes
//! the contact batches its particles own, and finishes each tile of its particles as soon as
//! every contact that touches the tile is computed. A thread so finishes the particles whose
//! contacts it computed, while their results are in its core's caches, where in the two
//! whole-bed launches (contacts, then finish) the threads split the contacts and the particles
//! each evenly, and a particle's results are often another core's (2 threads: 7 % faster at
//! 1.6k, 19 % at 16k than the two launches, perf/RESULTS.md). On one core the same order gains
//! nothing over the launches (measured up to 160k), so one thread runs the launches.
//!
//! Each batch and each chunk runs once, with the same operations as in the two launches: a
//! contact reads its particles' state before either is finished (a chunk waits for the
//! contacts of every owner up to its particles' largest touching owner, and a batch after that
//! holds only larger owners, whose partners' chunks have not run), so the results are bitwise
//! those of the two launches. A particle that another group's contacts touch, or that a batch
//! shared by two groups touches, is finished in a second launch (the shared batches first,
//! then the deferred chunks).
//! CPU only: a GPU runs the two launches, where a thread is a contact or a particle.
#include <granmix/in_order_plan.hpp>
#include <kernels/compute_forces.hpp>
#include <kernels/integrator_chunk.hpp>

#include <algorithm>
#include <string>
#include <vector>

namespace granmix {

namespace detail {

//! Splits particles 0 .. n - 1 into `groups` runs of whole chunks of about equal work, a
//! particle's work counted as two contacts (the two passes' costs per particle and per contact
//! on one core, perf/RESULTS.md's per-kernel table).
template <class Mem>
std::vector<int> balanced_chunk_bounds(const NeighborList<Mem>& list, const int n, const int chunk_size,
                                       const int groups) {
  const int chunks = (n + chunk_size - 1) / chunk_size;
  auto work = [&](const int chunk) {
    const int p = chunk * chunk_size < n ? chunk * chunk_size : n;
    return static_cast<double>(list.row_start(p)) + 2.0 * p;
  };
  std::vector<int> bounds(groups + 1, chunks);
  bounds[0] = 0;
  int k = 0;
  for (int g = 1; g < groups; ++g) {
    const double target = work(chunks) * g / groups;
    while (k < chunks && work(k) < target) ++k;
    bounds[g] = k;
  }
  return bounds;
}

//! For each boundary between groups (element offset `at` of rows in a flat batched array of
//! width W): the batch it cuts, or -1; the full batches of group g are then
//! [ceil(at_g / W), floor(at_{g+1} / W)), the last group's up to `batches`.
struct BatchSplit {
  std::vector<int> begin, end, shared;
};
inline BatchSplit split_batches(const std::vector<int>& at, const int width, const int batches) {
  const int groups = static_cast<int>(at.size()) - 1;
  BatchSplit b;
  for (int g = 0; g < groups; ++g) {
    const int lo = (at[g] + width - 1) / width;
    const int hi = g + 1 == groups ? batches : at[g + 1] / width;
    b.begin.push_back(lo);
    b.end.push_back(hi > lo ? hi : lo);
    if (g > 0 && at[g] % width != 0 && (b.shared.empty() || b.shared.back() != at[g] / width))
      b.shared.push_back(at[g] / width);
  }
  return b;
}

template <class Mem>
Kokkos::View<int*, Mem> to_view(const char* label, const std::vector<int>& v) {
  Kokkos::View<int*, Mem> out(Kokkos::view_alloc(std::string(label), Kokkos::WithoutInitializing), v.size());
  for (std::size_t k = 0; k < v.size(); ++k) out(k) = v[k];
  return out;
}

}  // namespace detail

//! The plan for `groups` threads over the n particles of `list` and `walls` (host-accessible
//! memory: the CPU backends), for contact batches of Width lanes. Needs the list's first_owner and last_owner
//! (build_neighbors).
template <class Mem, int Width>
InOrderPlan<Mem> make_in_order_plan(const NeighborList<Mem>& list, const WallList<Mem>& walls, const int n,
                                    const int chunk_size, const int groups) {
  static_assert(Kokkos::SpaceAccessibility<Kokkos::HostSpace, Mem>::accessible, "the in-order step is CPU only");
  InOrderPlan<Mem> plan;
  plan.groups = groups;
  const std::vector<int> bounds = detail::balanced_chunk_bounds(list, n, chunk_size, groups);
  std::vector<int> first(groups + 1), pair_at(groups + 1), wall_at(groups + 1);
  for (int g = 0; g <= groups; ++g) {
    first[g] = bounds[g] * chunk_size < n ? bounds[g] * chunk_size : n;
    pair_at[g] = list.row_start(first[g]);
    wall_at[g] = walls.row_start(first[g]);
  }
  const detail::BatchSplit pairs = detail::split_batches(pair_at, Width, (list.contacts + Width - 1) / Width);
  const detail::BatchSplit wall = detail::split_batches(wall_at, Width, (walls.contacts + Width - 1) / Width);
  // A group's own particles start past the owners of the batch it shares with the group
  // below and end before those of the batch it shares with the group above.
  std::vector<int> lo(groups), hi(groups);
  for (int g = 0; g < groups; ++g) {
    lo[g] = first[g];
    hi[g] = first[g + 1];
    if (g > 0 && pair_at[g] % Width != 0) {
      const int last = pair_at[g] / Width * Width + Width - 1;
      lo[g] = std::max(lo[g], list.owner(std::min(last, list.contacts - 1)) + 1);
    }
    if (g > 0 && wall_at[g] % Width != 0) {
      const int last = wall_at[g] / Width * Width + Width - 1;
      lo[g] = std::max(lo[g], walls.particle(std::min(last, walls.contacts - 1)) + 1);
    }
    if (g + 1 < groups && pair_at[g + 1] % Width != 0)
      hi[g] = std::min(hi[g], list.owner(pair_at[g + 1] / Width * Width));
    if (g + 1 < groups && wall_at[g + 1] % Width != 0)
      hi[g] = std::min(hi[g], walls.particle(wall_at[g + 1] / Width * Width));
  }
  std::vector<int> deferred;
  if (groups > 1)
    for (int g = 0; g < groups; ++g)
      for (int k = bounds[g]; k < bounds[g + 1]; ++k)
        for (int p = k * chunk_size; p < std::min(n, (k + 1) * chunk_size); ++p)
          if (list.first_owner(p) < lo[g] || list.last_owner(p) >= hi[g]) {
            deferred.push_back(k);
            break;
          }
  plan.chunk_begin = detail::to_view<Mem>("granmix::InOrderPlan::chunk_begin", bounds);
  plan.pair_begin = detail::to_view<Mem>("granmix::InOrderPlan::pair_begin", pairs.begin);
  plan.pair_end = detail::to_view<Mem>("granmix::InOrderPlan::pair_end", pairs.end);
  plan.wall_begin = detail::to_view<Mem>("granmix::InOrderPlan::wall_begin", wall.begin);
  plan.wall_end = detail::to_view<Mem>("granmix::InOrderPlan::wall_end", wall.end);
  plan.inner_lo = detail::to_view<Mem>("granmix::InOrderPlan::inner_lo", lo);
  plan.inner_hi = detail::to_view<Mem>("granmix::InOrderPlan::inner_hi", hi);
  plan.shared_pairs = detail::to_view<Mem>("granmix::InOrderPlan::shared_pairs", pairs.shared);
  plan.shared_walls = detail::to_view<Mem>("granmix::InOrderPlan::shared_walls", wall.shared);
  plan.deferred_chunks = detail::to_view<Mem>("granmix::InOrderPlan::deferred_chunks", deferred);
  plan.n_shared_pairs = static_cast<int>(pairs.shared.size());
  plan.n_shared_walls = static_cast<int>(wall.shared.size());
  plan.n_deferred = static_cast<int>(deferred.size());
  return plan;
}

//! The first launch: group g's contacts and the chunks it finishes (Finish: GearCorrect or
//! VerletFinish, with its step<StartNext>(chunk)).
template <class ExecSpace, class Pairs, class Walls, class Finish, bool StartNext>
struct InOrderGroups {
  using mem = typename ExecSpace::memory_space;
  Pairs pairs;
  Walls walls;
  Finish finish;
  InOrderPlan<mem> plan;
  Kokkos::View<int*, mem> row_start, wall_row_start, first_owner, last_owner;
  int n;

  //! Chunks per tile: a tile's contacts run, then its chunks' finishes. 256 particles' state,
  //! contacts and results (about 330 kB) stay in a core's L2; per chunk (8 particles) the two
  //! passes' streams alternate too finely (one chunk per tile: 26 % slower at 160k on one core
  //! than 32, 8 chunks: 10 %; 128 chunks: as 32, measured).
  static constexpr int kTile = 32;
  KOKKOS_INLINE_FUNCTION bool own_chunk(const int p0, const int p1, const int lo, const int hi) const {
    for (int p = p0; p < p1; ++p)
      if (first_owner(p) < lo || last_owner(p) >= hi) return false;
    return true;
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int g, real& worst) const {
    constexpr int C = kStepChunk<ExecSpace>;
    int next_pair = plan.pair_begin(g), next_wall = plan.wall_begin(g);
    const int pair_stop = plan.pair_end(g), wall_stop = plan.wall_end(g);
    const int lo = plan.inner_lo(g), hi = plan.inner_hi(g);
    int reach = -1;  // every contact of the owners up to `reach` is wanted before the chunk runs
    const int k_end = plan.chunk_begin(g + 1);
    for (int t0 = plan.chunk_begin(g); t0 < k_end; t0 += kTile) {
      const int t1 = t0 + kTile < k_end ? t0 + kTile : k_end;
      int last_p = -1;
      for (int k = t0; k < t1; ++k) {
        const int p0 = k * C, p1 = p0 + C < n ? p0 + C : n;
        if (!own_chunk(p0, p1, lo, hi)) continue;
        for (int p = p0; p < p1; ++p)
          if (last_owner(p) > reach) reach = last_owner(p);
        last_p = p1;
      }
      if (last_p < 0) continue;
      const int pair_want = (row_start(reach + 1) + Pairs::W - 1) / Pairs::W;
      for (; next_pair < pair_want && next_pair < pair_stop; ++next_pair) pairs(next_pair);
      const int wall_want = (wall_row_start(last_p) + Walls::W - 1) / Walls::W;
      for (; next_wall < wall_want && next_wall < wall_stop; ++next_wall) walls(next_wall);
      for (int k = t0; k < t1; ++k) {
        const int p0 = k * C, p1 = p0 + C < n ? p0 + C : n;
        if (!own_chunk(p0, p1, lo, hi)) continue;  // the second launch finishes it
        const real disp2 = finish.template step<StartNext>(k);
        if (disp2 > worst) worst = disp2;
      }
    }
    for (; next_pair < pair_stop; ++next_pair) pairs(next_pair);
    for (; next_wall < wall_stop; ++next_wall) walls(next_wall);
  }
};

//! The second launch's first part: the batches two groups share.
template <class ExecSpace, class Pairs, class Walls>
struct InOrderSharedBatches {
  using mem = typename ExecSpace::memory_space;
  Pairs pairs;
  Walls walls;
  InOrderPlan<mem> plan;
  KOKKOS_INLINE_FUNCTION void operator()(const int b) const {
    if (b < plan.n_shared_pairs)
      pairs(plan.shared_pairs(b));
    else
      walls(plan.shared_walls(b - plan.n_shared_pairs));
  }
};

//! Its second part: the deferred chunks.
template <class ExecSpace, class Finish, bool StartNext>
struct InOrderDeferred {
  using mem = typename ExecSpace::memory_space;
  Finish finish;
  Kokkos::View<int*, mem> chunks;
  KOKKOS_INLINE_FUNCTION void operator()(const int k, real& worst) const {
    const real disp2 = finish.template step<StartNext>(chunks(k));
    if (disp2 > worst) worst = disp2;
  }
};

//! One step's contacts and finish in storage order (plan: make_in_order_plan for the current
//! lists); returns, with StartNext, the largest squared displacement since the list build after
//! the next step's start (else 0).
template <class ExecSpace, class Normal, bool StartNext, class Finish, class R = simd::PackFor<ExecSpace>>
real in_order_step(const ExecSpace& space, const ParticleStore<typename ExecSpace::memory_space>& s,
                   const NeighborList<typename ExecSpace::memory_space>& list,
                   const WallList<typename ExecSpace::memory_space>& walls,
                   const DeviceGuard<typename ExecSpace::memory_space>& guard, const ForceParams& params,
                   const InOrderPlan<typename ExecSpace::memory_space>& plan, const Finish& finish) {
  const auto batches = contact_batches<ExecSpace, Normal, R>(s, list, walls, guard, params);
  using Pairs = decltype(batches.pairs);
  using Walls = decltype(batches.walls);
  real worst = 0, deferred_worst = 0;
  Kokkos::parallel_reduce("granmix::InOrderStep", Kokkos::RangePolicy<ExecSpace>(space, 0, plan.groups),
                          InOrderGroups<ExecSpace, Pairs, Walls, Finish, StartNext>{
                              batches.pairs, batches.walls, finish, plan, list.row_start, walls.row_start,
                              list.first_owner, list.last_owner, s.size()},
                          Kokkos::Max<real>(worst));
  if (plan.n_shared_pairs + plan.n_shared_walls > 0)
    Kokkos::parallel_for("granmix::InOrderStep::shared",
                         Kokkos::RangePolicy<ExecSpace>(space, 0, plan.n_shared_pairs + plan.n_shared_walls),
                         InOrderSharedBatches<ExecSpace, Pairs, Walls>{batches.pairs, batches.walls, plan});
  if (plan.n_deferred > 0)
    Kokkos::parallel_reduce("granmix::InOrderStep::deferred", Kokkos::RangePolicy<ExecSpace>(space, 0, plan.n_deferred),
                            InOrderDeferred<ExecSpace, Finish, StartNext>{finish, plan.deferred_chunks},
                            Kokkos::Max<real>(deferred_worst));
  return worst > deferred_worst ? worst : deferred_worst;
}

}  // namespace granmix
