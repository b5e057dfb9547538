#pragma once
//! P_B without the stroke ends: the bar's schedule (BarMotion in granmix/walls.hpp) is a
//! triangle wave of period T that starts at its leftmost position at t = 0; it turns at
//! t_k = k T / 2, k = 1, 2, ... (the right end at odd k, the left end at even k). t = 0, where
//! the bar starts from rest, is not a stroke end. Near a stroke end the bar wedges particles
//! against the end wall, and when they pop out Pi(t) spikes (README, "Stability guard"); to say
//! how much of P_B those events are, P_B is also taken over
//!   W' = [t1, t2] minus the union of [t_k - h, t_k + h]
//! (h the half-width, `--exclude-stroke-ends h` or analysis.exclude_stroke_ends):
//!   P_B,n' = sqrt( (1/|W'|) int_{W'} Pi_n(t)^2 dt ),  P_B' = sqrt(sum_n P_B,n'^2),
//! with the same piecewise-linear Pi_n^2 as time_averaged. h is in [0, T/4): wider intervals
//! would leave nothing between two stroke ends.
#include "analysis/mixing.hpp"

#include <granmix/walls.hpp>

#include <array>
#include <vector>

namespace granmix {
struct Scene;
}

namespace granmix::analysis {

//! The bar schedule of a scene as the engine builds it (period and stroke; the position does
//! not matter here). std::invalid_argument without a [stirrer].
BarMotion bar_schedule(const Scene& scene);

//! The stroke ends t_k = k T / 2 (k >= 1) in [t1, t2]; none when the bar does not move
//! (stroke 0).
std::vector<double> stroke_end_times(const BarMotion& bar, double t1, double t2);

//! [t1, t2] minus the intervals [t_k - h, t_k + h] of every stroke end t_k (those just outside
//! [t1, t2] included): the kept pieces, sorted, disjoint, each of positive length.
//! std::invalid_argument unless 0 <= h < T/4 and t1 < t2.
std::vector<std::array<double, 2>> kept_intervals(const BarMotion& bar, double half_width, double t1, double t2);

struct StrokeEndAverage {
  TimeAverage full;             //!< P_B over [t1, t2] clipped to the samples (time_averaged)
  TimeAverage without;          //!< P_B over the kept pieces; t1, t2 as in full, samples: rows kept
  double half_width = 0;        //!< h [s]
  double kept_time = 0;         //!< |W'| [s]
  std::size_t stroke_ends = 0;  //!< stroke ends whose interval meets the window
};

//! Both P_B of a sampled Pi_n(t) series over [t1, t2] (clipped to the samples, as
//! time_averaged), full and without the stroke ends. Throws std::invalid_argument as
//! time_averaged and kept_intervals, and when nothing of the window is kept.
StrokeEndAverage time_averaged_without_stroke_ends(const std::vector<double>& t, const std::vector<double>& Pi_x,
                                                   const std::vector<double>& Pi_y, const std::vector<double>& Pi_z,
                                                   double t1, double t2, const BarMotion& bar, double half_width);

}  // namespace granmix::analysis
