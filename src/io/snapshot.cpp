#include <io/snapshot.hpp>

#include <algorithm>
#include <numeric>
#include <type_traits>

namespace granmix {

// The file stores ids as int64; the store's gid type must match (named gid_t, later GlobalId).
static_assert(std::is_same_v<typename decltype(HostParticles::gid)::value_type, std::int64_t>,
              "particle ids are stored as int64");

Snapshot make_snapshot(double t, const HostParticles& store) {
  const std::size_t n = static_cast<std::size_t>(store.size());
  // The engine reorders storage at neighbor-list rebuilds; files are ordered by id so that
  // snapshots compare row by row.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&store](std::size_t a, std::size_t b) { return store.gid(a) < store.gid(b); });

  Snapshot snap;
  snap.t = t;
  snap.x.resize(3 * n);
  snap.v.resize(3 * n);
  snap.w.resize(3 * n);
  snap.r.resize(n);
  snap.id.resize(n);
  for (std::size_t row = 0; row < n; ++row) {
    const std::size_t i = order[row];
    for (std::size_t k = 0; k < 3; ++k) {  // the store's layout is the engine's; the snapshot is row-major
      snap.x[3 * row + k] = store.x(i, k);
      snap.v[3 * row + k] = store.v(i, k);
      snap.w[3 * row + k] = store.w(i, k);
    }
    snap.r[row] = store.radius(i);
    snap.id[row] = store.gid(i);
  }
  return snap;
}

HostParticles make_store(const Snapshot& snap) {
  const std::size_t n = snap.size();
  HostParticles store(static_cast<int>(n));
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < 3; ++k) {
      store.x(i, k) = snap.x[3 * i + k];
      store.v(i, k) = snap.v[3 * i + k];
      store.w(i, k) = snap.w[3 * i + k];
    }
    store.radius(i) = snap.r[i];
    store.gid(i) = snap.id[i];
  }
  return store;
}

}  // namespace granmix
