#pragma once
//! The step's two passes, the contacts and the integrator's finish (Gear's corrector with the
//! next predictor, or Verlet's last kick with the next drift, each gathering its forces), in
//! storage order on CPU threads: each thread takes one contiguous group of particles, computes
//! the contact batches its particles own, and finishes each tile of its particles as soon as
//! every contact that touches the tile is computed. A thread so finishes the particles whose
//! contacts it computed, while their results are in its core's caches, where in the two
//! whole-bed launches (contacts, then finish) the threads split the contacts and the particles
//! each evenly, and a particle's results are often another core's (2 threads: the step's time
//! 12-15 % lower at 160k and 1.6M than with the two launches; at 1.6k and 16k 6-27 % lower in
//! one series and the same in another, in a half hour when moving data between the cores cost
//! less, perf/RESULTS.md). On one core the same order gains nothing over the launches
//! (measured at 1.6k and 160k), so one thread runs the launches unless a group count is given.
//!
//! Each batch and each chunk runs once, with the same operations as in the two launches: a
//! contact reads its particles' state before either is finished (a chunk waits for the
//! contacts of every owner up to its particles' largest touching owner, and a batch after that
//! holds only larger owners, whose partners' chunks have not run), so the results are bitwise
//! those of the two launches. A particle that another group's contacts touch, or that a batch
//! shared by two groups touches, is finished in a second launch. The shared batches (at most
//! one of pairs and one of walls per group boundary) run in the first launch, by the last group
//! before it finishes anything: every particle they touch is deferred, and their padded tail
//! lanes read only the last particle, the last group's own; so they need no launch of their
//! own (which cost 2.5 µs of a 60 µs step at 1.6k with 2 threads, kernel timers).
//! CPU only: a GPU runs the two launches, where a thread is a contact or a particle.
#include <granmix/in_order_plan.hpp>
#include <kernels/compute_forces.hpp>
#include <kernels/integrator_chunk.hpp>

#include <algorithm>
#include <string>

namespace granmix {

//! Makes or renews `plan` for `groups` threads over the n particles of `list` and `walls`
//! (host-accessible memory: the CPU backends), for contact batches of Width lanes, at each list
//! build; needs the list's first_owner and last_owner (build_neighbors). Its Views are kept
//! from build to build (made anew only when the group or chunk count grows): a settling bed
//! rebuilds every few steps.
template <class Mem, int Width>
void renew_in_order_plan(InOrderPlan<Mem>& plan, const NeighborList<Mem>& list, const WallList<Mem>& walls, const int n,
                         const int chunk_size, const int groups) {
  static_assert(Kokkos::SpaceAccessibility<Kokkos::HostSpace, Mem>::accessible, "the in-order step is CPU only");
  using Ints = Kokkos::View<int*, Mem>;
  const int chunks = (n + chunk_size - 1) / chunk_size;
  auto make = [](const char* label, const int size) {
    return Ints(Kokkos::view_alloc(std::string("granmix::InOrderPlan::") + label, Kokkos::WithoutInitializing), size);
  };
  if (plan.groups != groups) {
    plan.groups = groups;
    plan.chunk_begin = make("chunk_begin", groups + 1);
    plan.pair_begin = make("pair_begin", groups), plan.pair_end = make("pair_end", groups);
    plan.wall_begin = make("wall_begin", groups), plan.wall_end = make("wall_end", groups);
    plan.inner_lo = make("inner_lo", groups), plan.inner_hi = make("inner_hi", groups);
    plan.shared_pairs = make("shared_pairs", groups), plan.shared_walls = make("shared_walls", groups);
  }
  if (static_cast<int>(plan.deferred_chunks.extent(0)) < chunks) {
    plan.deferred_chunks = make("deferred_chunks", chunks);
    plan.chunk_reach = make("chunk_reach", chunks);
  }

  // Groups of whole chunks of about equal work, a particle counted as two contacts (the two
  // passes' costs per particle and per contact on one core, perf/RESULTS.md's per-kernel table).
  auto first_particle = [&](const int chunk) { return chunk * chunk_size < n ? chunk * chunk_size : n; };
  auto work = [&](const int chunk) {
    const int p = first_particle(chunk);
    return static_cast<double>(list.row_start(p)) + 2.0 * p;
  };
  plan.chunk_begin(0) = 0;
  plan.chunk_begin(groups) = chunks;
  for (int g = 1, k = 0; g < groups; ++g) {
    const double target = work(chunks) * g / groups;
    while (k < chunks && work(k) < target) ++k;
    plan.chunk_begin(g) = k;
  }

  // Per group the batches wholly inside its particles' rows ([ceil(at_g / W), floor(at_g+1 / W)),
  // the last group's to the padded end); a batch cut by a boundary is shared, and the group's
  // own particles start past the owners of the batch it shares below and end before those of
  // the batch it shares above.
  auto split = [&](const Kokkos::View<int*, Mem>& row_start, const Kokkos::View<int*, Mem>& who, const int contacts,
                   const Ints& begin, const Ints& end, const Ints& shared) {
    const int batches = (contacts + Width - 1) / Width;
    int count = 0;
    for (int g = 0; g < groups; ++g) {
      const int at = row_start(first_particle(plan.chunk_begin(g)));
      const int at_next = row_start(first_particle(plan.chunk_begin(g + 1)));
      const int lo = (at + Width - 1) / Width, hi = g + 1 == groups ? batches : at_next / Width;
      begin(g) = lo;
      end(g) = hi > lo ? hi : lo;
      if (g > 0 && at % Width != 0) {
        const int cut = at / Width;
        if (count == 0 || shared(count - 1) != cut) shared(count++) = cut;
        const int above = who(std::min(cut * Width + Width - 1, contacts - 1)) + 1;
        const int below = who(cut * Width);
        plan.inner_lo(g) = std::max(plan.inner_lo(g), above);
        plan.inner_hi(g - 1) = std::min(plan.inner_hi(g - 1), below);
      }
    }
    return count;
  };
  for (int g = 0; g < groups; ++g) {
    plan.inner_lo(g) = first_particle(plan.chunk_begin(g));
    plan.inner_hi(g) = first_particle(plan.chunk_begin(g + 1));
  }
  plan.n_shared_pairs =
      split(list.row_start, list.owner, list.contacts, plan.pair_begin, plan.pair_end, plan.shared_pairs);
  plan.n_shared_walls =
      split(walls.row_start, walls.particle, walls.contacts, plan.wall_begin, plan.wall_end, plan.shared_walls);

  // Each chunk's reach, and the chunks with a particle that another group's contacts or a
  // shared batch touch (one group: none).
  int deferred = 0;
  for (int g = 0; g < groups; ++g)
    for (int k = plan.chunk_begin(g); k < plan.chunk_begin(g + 1); ++k) {
      int reach = -1;
      for (int p = first_particle(k); p < first_particle(k + 1); ++p) {
        if (groups > 1 && (list.first_owner(p) < plan.inner_lo(g) || list.last_owner(p) >= plan.inner_hi(g))) {
          reach = -1;
          break;
        }
        reach = std::max(reach, list.last_owner(p));
      }
      plan.chunk_reach(k) = reach;
      if (reach < 0) plan.deferred_chunks(deferred++) = k;
    }
  plan.n_deferred = deferred;
}

//! The first launch: group g's contacts and the chunks it finishes (Finish: GearCorrect or
//! VerletFinish, with its step<StartNext>(chunk)); the last group first computes the shared
//! batches.
template <class ExecSpace, class Pairs, class Walls, class Finish, bool StartNext>
struct InOrderGroups {
  using mem = typename ExecSpace::memory_space;
  // By address: the launch runs on the host's threads within in_order_step's frame, where these
  // live; held by value, each step's copies would count up and down the reference counts of
  // some 130 Views (the host's work between two launches, while the other threads wait).
  const Pairs* pairs;
  const Walls* walls;
  const Finish* finish;
  const InOrderPlan<mem>* plan;
  const int* row_start;
  const int* wall_row_start;
  int n;

  //! Chunks per tile: a tile's contacts run, then its chunks' finishes. 256 particles' state,
  //! contacts and results (about 330 kB) stay in a core's L2; per chunk (8 particles) the two
  //! passes' streams alternate too finely (one chunk per tile: 26 % slower at 160k on one core
  //! than 32, 8 chunks: 10 %; 128 chunks: as 32, measured).
  static constexpr int kTile = 32;

  KOKKOS_INLINE_FUNCTION void operator()(const int g, real& worst) const {
    constexpr int C = kStepChunk<ExecSpace>;
    int next_pair = plan->pair_begin(g), next_wall = plan->wall_begin(g);
    const int pair_stop = plan->pair_end(g), wall_stop = plan->wall_end(g);
    if (g + 1 == plan->groups) {
      for (int b = 0; b < plan->n_shared_pairs; ++b) (*pairs)(plan->shared_pairs(b));
      for (int b = 0; b < plan->n_shared_walls; ++b) (*walls)(plan->shared_walls(b));
    }
    int reach = -1;  // every contact of the owners up to `reach` is wanted before the tile's chunks run
    const int k_end = plan->chunk_begin(g + 1);
    for (int t0 = plan->chunk_begin(g); t0 < k_end; t0 += kTile) {
      const int t1 = t0 + kTile < k_end ? t0 + kTile : k_end;
      int last_p = -1;
      for (int k = t0; k < t1; ++k) {
        const int chunk_reach = plan->chunk_reach(k);
        if (chunk_reach < 0) continue;
        if (chunk_reach > reach) reach = chunk_reach;
        last_p = (k + 1) * C < n ? (k + 1) * C : n;
      }
      if (last_p < 0) continue;
      const int pair_want = (row_start[reach + 1] + Pairs::W - 1) / Pairs::W;
      for (; next_pair < pair_want && next_pair < pair_stop; ++next_pair) (*pairs)(next_pair);
      const int wall_want = (wall_row_start[last_p] + Walls::W - 1) / Walls::W;
      for (; next_wall < wall_want && next_wall < wall_stop; ++next_wall) (*walls)(next_wall);
      for (int k = t0; k < t1; ++k) {
        if (plan->chunk_reach(k) < 0) continue;  // deferred: the second launch finishes it
        const real disp2 = finish->template step<StartNext>(k);
        if (disp2 > worst) worst = disp2;
      }
    }
    for (; next_pair < pair_stop; ++next_pair) (*pairs)(next_pair);
    for (; next_wall < wall_stop; ++next_wall) (*walls)(next_wall);
  }
};

//! The second launch: the deferred chunks.
template <class ExecSpace, class Finish, bool StartNext>
struct InOrderDeferred {
  const Finish* finish;  // by address, as in InOrderGroups
  const int* chunks;
  KOKKOS_INLINE_FUNCTION void operator()(const int k, real& worst) const {
    const real disp2 = finish->template step<StartNext>(chunks[k]);
    if (disp2 > worst) worst = disp2;
  }
};

//! One step's contacts and finish in storage order (plan: renew_in_order_plan for the current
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
  Kokkos::parallel_reduce(
      "granmix::InOrderStep", Kokkos::RangePolicy<ExecSpace>(space, 0, plan.groups),
      InOrderGroups<ExecSpace, Pairs, Walls, Finish, StartNext>{
          &batches.pairs, &batches.walls, &finish, &plan, list.row_start.data(), walls.row_start.data(), s.size()},
      Kokkos::Max<real>(worst));
  if (plan.n_deferred > 0)
    Kokkos::parallel_reduce("granmix::InOrderStep::deferred", Kokkos::RangePolicy<ExecSpace>(space, 0, plan.n_deferred),
                            InOrderDeferred<ExecSpace, Finish, StartNext>{&finish, plan.deferred_chunks.data()},
                            Kokkos::Max<real>(deferred_worst));
  return worst > deferred_worst ? worst : deferred_worst;
}

}  // namespace granmix
