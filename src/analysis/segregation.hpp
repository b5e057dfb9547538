#pragma once
//! Segregation measures of the paper: the mean height <y_{r1,r2}> of the particles with
//! r1 <= r <= r2, the packed-bed height H_PB, and <Y> = <y> / H_PB for the "small" (lowest
//! 20% of the radius range) and "large" (highest 20%) particles and for all of them.
//!
//! H_PB (the paper leaves it open): the footprint of the box (the two horizontal
//! axes, x and z in the paper's scene) is cut into columns of edge >= `column`
//! (floor(extent / column) per axis, at least one); a column's height is the highest top
//! (centre height + r) of the particles whose centre lies in it, measured from the floor;
//! H_PB is the median of the heights of the columns that hold a particle (empty columns are
//! skipped, so a bed that leaves part of the floor bare is not dragged down by it; with an even
//! count of such columns, the mean of the two middle heights). The median, not the mean: a
//! particle thrown up above the bed lifts one column, which moves the median of the paper's 100
//! columns by at most the gap between two neighbouring column heights, where it moved the mean
//! by its height over 100. The default column edge is one largest diameter, 2 r_max: wide
//! enough that a column almost always holds a particle, narrow enough to follow the heap the
//! bar pushes up. The top-most sphere of a column sits a fraction of a radius above the mean
//! surface, so H_PB reads slightly high; <Y> of a well-mixed bed is then a little below 1/2.
#include <array>
#include <vector>

namespace granmix::analysis {

//! The closed radius intervals [lo, hi] of the "small" and "large" classes.
struct RadiusClasses {
  std::array<double, 2> small{0, 0}, large{0, 0};
};

//! small = [rmin, rmin + f (rmax - rmin)], large = [rmax - f (rmax - rmin), rmax] (f = 0.2 in
//! the paper). Throws std::invalid_argument unless 0 <= rmin <= rmax and 0 < f <= 1.
RadiusClasses radius_classes(double rmin, double rmax, double fraction = 0.2);

//! <y> over the particles with r1 <= r_i <= r2; y holds one height per particle. NaN when no
//! particle is in the interval (a class may be empty in a small bed). Throws
//! std::invalid_argument for sizes that differ.
double mean_height(const std::vector<double>& y, const std::vector<double>& r, double r1, double r2);

struct BedFootprint {
  int up_axis = 1;                 //!< vertical axis (0, 1, 2), opposite to gravity
  double floor = 0;                //!< floor coordinate along up_axis
  std::array<double, 2> lo{0, 0};  //!< footprint bounds on the other two axes, in increasing axis order
  std::array<double, 2> hi{0, 0};
  double column = 0;  //!< column edge target [m] (at least this wide)
};

//! H_PB of one state (x: 3 per particle, row-major): the median column height (above).
//! Particles whose centre lies outside the footprint are left out. 0 when no column holds a
//! particle. Throws std::invalid_argument for
//! mismatched sizes, up_axis outside 0..2, an empty footprint or column <= 0.
double bed_height(const std::vector<double>& x, const std::vector<double>& r, const BedFootprint& bed);

//! The median of values: the middle one after sorting, or the mean of the two middle ones for
//! an even count; 0 for none.
double median(std::vector<double> values);

}  // namespace granmix::analysis
