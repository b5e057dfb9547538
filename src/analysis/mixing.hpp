#pragma once
//! Mixing measures of the paper ("Characterization of mixing and segregation"), as pure host
//! functions over particle states laid out as in Snapshot (x[3*i + k], row-major N x 3).
//!
//!   V_i     = mean velocity of the particles j with |x_j - x_i| <= R_V (i itself included)
//!   v'_i    = v_i - V_i
//!   Pi_n(t) = sqrt( (1/N) sum_i v'_{n,i}^2 ),  Pi = sqrt(Pi_x^2 + Pi_y^2 + Pi_z^2)
//!   P_B,n   = sqrt( (1/(t2 - t1)) int_{t1}^{t2} Pi_n(t)^2 dt ),  P_B = sqrt(sum_n P_B,n^2)
//! P_B is the RMS over time of Pi_n (the paper's first form; its second equality, with
//! int Pi dt, is a misprint). Units follow the input (m/s in, m/s out).
#include <cstddef>
#include <vector>

namespace granmix::analysis {

//! V_i for every particle, 3 per particle (row-major). j counts as a neighbour of i when
//! dx*dx + dy*dy + dz*dz <= rv*rv (evaluated in that order, no contraction). A cell list with cells of edge >= rv
//! over the particles' bounding box (radius_search_grid.hpp) makes it O(N); for each i the neighbours are summed in a
//! fixed order (cells by z, y, x, then particle index), so equal input gives equal output.
//! Throws std::invalid_argument for x, v of different or non-multiple-of-3 size, rv <= 0 or
//! a non-finite position.
std::vector<double> local_mean_velocity(const std::vector<double>& x, const std::vector<double>& v, double rv);

struct MixingParameters {
  double Pi_x = 0, Pi_y = 0, Pi_z = 0;  //!< RMS of the fluctuating velocity per axis
  double Pi = 0;                        //!< sqrt(Pi_x^2 + Pi_y^2 + Pi_z^2)
};

//! Pi(t) of one state. Throws as local_mean_velocity, and for N = 0.
MixingParameters mixing_parameters(const std::vector<double>& x, const std::vector<double>& v, double rv);

struct TimeAverage {
  double P_B_x = 0, P_B_y = 0, P_B_z = 0, P_B = 0;
  double t1 = 0, t2 = 0;    //!< the window actually integrated (the request clipped to the samples)
  std::size_t samples = 0;  //!< samples inside the requested window
};

//! The integral over [a, b] of a sampled f(t), f piecewise linear between the samples (the
//! trapezoidal rule; interpolated where a or b falls between two samples); the part of [a, b]
//! outside the samples counts nothing. t strictly increasing, one f per t (not checked). Every
//! time average of the analysis (P_B, the time means of Pi and <Y>) is this integral.
double integrated(const std::vector<double>& t, const std::vector<double>& f, double a, double b);

//! integrated() of p(t)^2: p^2 piecewise linear between the samples.
double integrated_square(const std::vector<double>& t, const std::vector<double>& p, double a, double b);

//! The time mean of f over [a, b] clipped to the samples, by integrated(); NaN when the
//! clipped window is empty.
double time_mean(const std::vector<double>& t, const std::vector<double>& f, double a, double b);

//! P_B over [t1, t2] from a sampled Pi_n(t) series (t strictly increasing). The integrand
//! Pi_n^2 is taken as piecewise linear between samples (the trapezoidal rule); where t1 or t2
//! falls between two samples, Pi_n^2 there is interpolated linearly. A window reaching past
//! the first or last sample is clipped to the samples (TimeAverage::t1/t2 say what was used).
//! Throws std::invalid_argument for series of unequal length, t not strictly increasing,
//! t1 >= t2, or fewer than 2 samples in [t1, t2].
TimeAverage time_averaged(const std::vector<double>& t, const std::vector<double>& Pi_x,
                          const std::vector<double>& Pi_y, const std::vector<double>& Pi_z, double t1, double t2);

}  // namespace granmix::analysis
