#pragma once
//! The two size classes the mixing indices compare (Lacey, nearest-neighbour): which particles
//! are "small", which "large", and which belong to neither (and are left out of both indices).
//!
//!   median     small: r <= the median radius of the state, large: r > it. Every particle belongs
//!              to a class (half of them each for distinct radii), as the two-class indices
//!              assume a binary mixture. The default (analysis.mixing_classes).
//!   y_classes  the classes of <Y> (segregation.hpp): small = the lowest, large = the highest
//!              class_fraction (0.2) of the radius range; the middle 60 % of the range is in
//!              neither, so the indices see the two extremes of the bed only.
#include "analysis/segregation.hpp"

#include <vector>

namespace granmix::analysis {

enum class ClassSplit { median, y_classes };

enum class SizeClass : signed char { neither = -1, small = 0, large = 1 };

//! The class of every particle of r (same order). y_classes: the closed intervals of
//! radius_classes; median: analysis::median of r (the mean of the two middle radii for an even
//! count), a radius equal to it counting as small.
std::vector<SizeClass> size_classes(const std::vector<double>& r, ClassSplit split, const RadiusClasses& y_classes);

}  // namespace granmix::analysis
