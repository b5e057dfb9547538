#pragma once
//! Height of a granular bed from particle positions and radii, a pure host function (reused by
//! the analysis of H_PB, the bed height the paper's mixing measures refer to).
//!
//! The footprint (the two horizontal axes) is cut into square-ish columns; a column's height
//! is the highest top (centre height + r) of the particles whose centre lies in it, measured
//! from the floor; a column with no particle counts as bare floor (0). The bed height is the
//! mean over all columns. With columns about one largest diameter wide almost every column
//! holds a particle; the top-most sphere of a column sits a fraction of a radius above the
//! mean surface, so the measure reads slightly high for coarse columns.
#include <array>
#include <cstddef>
#include <vector>

namespace granmix {

struct BedColumns {
  int up_axis = 1;                      //!< the vertical axis (0, 1, 2); heights grow along +up_axis
  double floor = 0;                     //!< coordinate of the floor along up_axis
  std::array<double, 2> lo{0, 0};       //!< footprint lower bounds, the other two axes in increasing order
  std::array<double, 2> hi{0, 0};       //!< footprint upper bounds
  double width = 0;                     //!< column edge target: ceil(extent / width) columns per axis
};

//! Mean column height. x: 3 per particle, row-major (as in Snapshot); r: one per particle.
//! Particles whose centre lies outside the footprint are ignored. Throws std::invalid_argument
//! for mismatched sizes, an empty footprint or width <= 0.
double mean_column_height(const std::vector<double>& x, const std::vector<double>& r, const BedColumns& columns);

}  // namespace granmix
