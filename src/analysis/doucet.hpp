#pragma once
//! Doucet et al. (2008): mixing from the correlation between a property the particles carry and
//! their current position. With p_i the property vector of particle i (m components) and x_i
//! its position, C is the m x 3 matrix of the Pearson correlations over the particles,
//!
//!   C_ab = sum_i (p_ia - <p_a>) (x_ib - <x_b>) / sqrt( sum_i (p_ia - <p_a>)^2  sum_i (x_ib - <x_b>)^2 ),
//!
//! and M = C C^T. Its largest eigenvalue lambda is the index: 1 where a property is fully
//! correlated with the position (unmixed), 0 where none is (mixed); its eigenvector says along
//! which combination of the property's components the mixing is poorest.
//!
//!   radius    p_i = r_i (m = 1): size segregation; lambda = |c|^2, c = C's one row, and the
//!             direction reported is c / |c|, the axis in space along which radius and position
//!             go together (signed: +y means the large particles above the small ones). It needs
//!             no reference. A bed layered in two equal parts reads lambda = 3/4, not 1, where
//!             the positions spread evenly through each layer (a two-valued class against a
//!             spread height is no perfect correlation; 3 L^2 / (4 L^2 - 1) for L lattice
//!             planes per layer).
//!   position  p_i = the particle's position at the run's t = 0 (m = 3, the settled bed): lambda
//!             starts near 1 and falls as the bed mixes; the direction is the eigenvector in
//!             the space of the initial positions (the initial coordinate that stays remembered),
//!             its sign chosen so that its largest component is positive.
//!
//! A coordinate (or a property component) that does not vary over the particles correlates
//! with nothing: its entries of C are 0. lambda can exceed 1 slightly where the coordinates
//! correlate among themselves (Doucet's definition does not decorrelate them; in a box-shaped
//! bed they barely do). The sums run over the particles in id order, so the result does not
//! depend on the storage order.
#include <array>
#include <cstdint>
#include <vector>

namespace granmix::analysis {

struct DoucetIndex {
  double lambda;                    //!< the largest eigenvalue of C C^T
  std::array<double, 3> direction;  //!< its direction (unit vector); NaN where lambda is 0 or NaN
};

//! The radius correlation of one state (x 3 per particle, r and id one per particle). NaN when
//! the radii do not vary or there are fewer than 2 particles. Throws std::invalid_argument for
//! sizes that differ or an id given twice.
DoucetIndex doucet_radius(const std::vector<double>& x, const std::vector<double>& r,
                          const std::vector<std::int64_t>& id);

//! The particles' positions at the reference time (t = 0), by id: id increasing, x 3 per id.
struct PositionReference {
  std::vector<std::int64_t> id;
  std::vector<double> x;
  std::size_t size() const { return id.size(); }
};

//! The reference of a state given in any order (e.g. the t = 0 snapshot). Throws as doucet_radius.
PositionReference make_position_reference(const std::vector<double>& x, const std::vector<std::int64_t>& id);

//! The initial-position correlation of one state against reference. NaN when the state's ids
//! are not the reference's (a particle more or less) or fewer than 2 particles. Throws as
//! doucet_radius.
DoucetIndex doucet_position(const std::vector<double>& x, const std::vector<std::int64_t>& id,
                            const PositionReference& reference);

}  // namespace granmix::analysis
