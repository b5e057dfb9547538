#pragma once
//! Lacey's mixing index M of a binary mixture (small against large, size_classes.hpp), from the
//! composition of sample cells on a grid over the bed:
//!
//!   p_c       the fraction of small particles in cell c: by volume, sum of r^3 of its small
//!             particles over sum of r^3 of its particles of both classes; by count, their numbers
//!   w_c       the cell's weight: its content in the same measure (sum of r^3, or its count)
//!   p         the fraction over the cells counted, sum_c w_c p_c / sum_c w_c
//!   sigma^2   the weighted variance of the cells' fractions, sum_c w_c (p_c - p)^2 / sum_c w_c
//!   sigma_0^2 = p (1 - p)      the variance of the fully segregated state (every cell pure)
//!   sigma_R^2 = p (1 - p) / n  that of a random mixture, n the mean number of class particles
//!                              per counted cell
//!   M = (sigma_0^2 - sigma^2) / (sigma_0^2 - sigma_R^2):  0 segregated, 1 random
//!
//! The grid: the box [lo, hi] (the domain) cut along each axis into floor(extent / cell) equal
//! cells (at least one), so every cell edge is >= cell and the cells fill the box exactly. A
//! particle belongs to the cell its centre lies in; cells are half-open, [lo + i e, lo + (i+1) e),
//! except the last along each axis, which holds its upper face too; a centre outside the box
//! counts in the nearest cell. A cell with fewer than min_count particles of the two classes is
//! left out (it would only add noise: the top layer the bed's surface cuts, a particle thrown up).
//!
//! The random value: by count, the cells' fractions of a random mixture have the variance
//! sigma_R^2 (N - n) / (N - 1) on average (hypergeometric, N the particles counted), so M is 1
//! up to that finite-bed factor. By volume, sigma_R^2 stays the count-based reference the
//! definition prescribes, while a random mixture's volume fractions have, to first order in
//! 1/n, the variance g p (1 - p) / n, g = <v^2 (s - p)^2> / (p (1 - p) <v>^2) over the particles
//! (v = r^3, s = 1 for a small one): a random polydisperse mixture reads 1 + (1 - g) / n. For
//! equal counts of two classes of different volume g < 1 (0.4 where they differ 8 times), so M
//! reads a little above 1, by less than 1/n.
//!
//! The sums run in a fixed order (cells by z, y, x; within a cell the particles by id), so the
//! same configuration in another storage order gives bitwise the same result.
#include "analysis/size_classes.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace granmix::analysis {

enum class LaceyFraction { volume, count };

struct LaceyParams {
  std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};  //!< the box the cells fill [m]
  double cell = 0;                                 //!< the cell edge wanted [m] (> 0)
  LaceyFraction fraction = LaceyFraction::volume;
  std::int64_t min_count = 1;  //!< cells with fewer class particles are left out (>= 1)
};

//! M with what it is made of. Every value is NaN where M is undefined: no cell counted, one
//! class absent from the counted cells (p = 0 or 1), or n <= 1 (sigma_R^2 = sigma_0^2).
struct LaceyIndex {
  double M;
  double p;             //!< the small class's fraction over the counted cells
  double n;             //!< mean class particles per counted cell
  double sigma2;        //!< sigma^2
  std::size_t cells;    //!< cells counted
  std::size_t counted;  //!< class particles in them
};

//! Lacey's M of one state: x 3 values per particle (row-major), r, id (unique) and classes one
//! per particle. Throws std::invalid_argument for sizes that differ, an id given twice, a box
//! that is empty along an axis, cell <= 0 or min_count < 1.
LaceyIndex lacey_index(const std::vector<double>& x, const std::vector<double>& r, const std::vector<std::int64_t>& id,
                       const std::vector<SizeClass>& classes, const LaceyParams& params);

}  // namespace granmix::analysis
