#pragma once
//! Host-side particle snapshot as stored in a granmix file: rows sorted by particle id, vector
//! fields row-major (x[3*i + k]), independent of the engine's storage order and View layout.
//!
//! Design note (extra per-snapshot fields): later fields (e.g. species, contact count) go into
//! the same group as further N or N x 3 datasets. The plan is a map name -> (values,
//! components) in Snapshot that the writer stores and lists in the XDMF; the reader reads the
//! required five and ignores datasets it does not know, so old readers keep working.
#include <granmix/particles.hpp>
#include <io/aligned_box.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace granmix {

struct Snapshot {
  double t = 0;
  std::vector<double> x, v, w;  //!< 3 per particle, row-major
  std::vector<double> r;
  std::vector<std::int64_t> id;  //!< the store's gid; increasing when produced by make_snapshot
  //! Where the domain box and the stirrer bar stood at t (optional: stored as the group
  //! attributes box_lo, box_hi, bar_lo, bar_hi when given; the XDMF sidecar draws them).
  std::optional<AlignedBox> box, bar;

  std::size_t size() const { return id.size(); }
};

//! Copies the written fields of a host store (x, v, w, radius, gid), sorted by gid.
Snapshot make_snapshot(double t, const HostParticles& store);

//! A host store with x, v, w, radius and gid from the snapshot, every other field zero
//! (call set_sphere_properties for mass and inertia).
HostParticles make_store(const Snapshot& snapshot);

}  // namespace granmix
