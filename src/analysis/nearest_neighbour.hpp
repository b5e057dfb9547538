#pragma once
//! The nearest-neighbour mixing index of a binary mixture (Godlieb et al. 2007), small against
//! large (size_classes.hpp):
//!
//!   f_i = the fraction of particle i's k nearest neighbours that belong to the other class
//!   NNM = mean_i f_i / (2 N_s N_l / (N (N - 1))),   N = N_s + N_l
//!
//! over the particles of the two classes (a particle of neither is no one's neighbour), the
//! neighbours by centre distance, i itself excluded, a tie at the k-th distance going to the
//! smaller id. 0 segregated (no particle has a neighbour of the other class), 1 random: in a
//! random arrangement of the classes over the same positions each neighbour of i belongs to the
//! other class with probability N_other / (N - 1), whoever the neighbours are, so the mean of
//! f_i is 2 N_s N_l / (N (N - 1)) on average, exactly (Godlieb's 2 / N sum f_i for equal classes
//! and large N). The counts are integers and the search is exact, so the index does not depend
//! on the storage order.
#include "analysis/size_classes.hpp"

#include <cstdint>
#include <vector>

namespace granmix::analysis {

//! NNM of one state: x 3 values per particle (row-major, finite), id (unique) and classes one
//! per particle, k >= 1. NaN when a class is empty or the two classes hold k particles or
//! fewer. Throws std::invalid_argument for sizes that differ, an id given twice or k < 1.
double nearest_neighbour_index(const std::vector<double>& x, const std::vector<std::int64_t>& id,
                               const std::vector<SizeClass>& classes, int k);

}  // namespace granmix::analysis
