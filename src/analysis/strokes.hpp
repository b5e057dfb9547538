#pragma once
//! A run stroke by stroke: the bar's schedule (BarMotion in granmix/walls.hpp) moves it
//! forward over [0, T/2] and back over [T/2, T], and so on; stroke k is [k T/2, (k+1) T/2]
//! (k = 0, 1, ...; even k forward along +x, odd k back). Per stroke inside the analysis window:
//!   P_B,k           P_B over the stroke alone (time_averaged over it),
//!   stalled,k       the fraction of its steps in which the force-limited drive stood still
//!                   (from the /timeseries column bar_stalled_steps; 0 with the rigid drive),
//!   travel,k        how far the bar got along the stroke's direction from where it stood at
//!                   the stroke's start (from bar_position; the stroke length with the rigid drive).
//! The strokes are blocks of equal length, long against the bed's correlation time (a stroke
//! turns the bed over), so they give P_B an error bar from one run: with b_k = P_B,k over the n
//! complete strokes of the window, P_B^2 is the mean of b_k^2 (when the strokes cover the
//! window), whose standard error is sd(b_k^2) / sqrt(n), and to first order
//!   SE(P_B) = sd(b_k^2) / (2 sqrt(n) P_B,blocks),   P_B,blocks = sqrt(mean b_k^2).
//! While the mixing slows down over the run the b_k fall, and that trend counts into the spread:
//! the block error then overstates the error of a stationary average.
#include "analysis/mixing.hpp"

#include <granmix/walls.hpp>

#include <cstddef>
#include <vector>

namespace granmix::analysis {

struct Stroke {
  std::size_t index = 0;  //!< k: the stroke [k T/2, (k+1) T/2]
  double t1 = 0, t2 = 0;  //!< [s]
  TimeAverage p_b;        //!< P_B over the stroke
  double pi_mean = 0;     //!< the plain time mean of Pi over the stroke [m/s]
  double stalled = 0;     //!< fraction of the stroke's steps the drive stood still (NaN: not recorded)
  double travel = 0;      //!< [m] (NaN: not recorded)
};

struct StrokeBlocks {
  std::vector<Stroke> strokes;  //!< the complete strokes inside the window, in time order
  double p_b = 0;               //!< P_B,blocks = sqrt(mean b_k^2) (NaN: no stroke)
  double p_b_sem = 0;           //!< its standard error from the blocks (NaN below 2 strokes)
};

//! What the strokes are computed from: a run's /timeseries columns (t strictly increasing, all
//! of equal length; Pi and the bar's columns may be empty: then pi_mean, stalled and travel are NaN).
struct StrokeSeries {
  const std::vector<double>& t;
  const std::vector<double>& Pi_x;
  const std::vector<double>& Pi_y;
  const std::vector<double>& Pi_z;
  const std::vector<double>& Pi;
  const std::vector<double>& bar_position;
  const std::vector<double>& bar_stalled_steps;
};

//! The complete strokes of bar's schedule inside [t1, t2] (clipped to the samples); dt [s] is
//! the run's step (stalled fractions count steps). A stroke needs 2 samples inside it.
//! std::invalid_argument for series of unequal length, t not increasing, t1 >= t2, a bar
//! without a period, or dt <= 0.
StrokeBlocks stroke_blocks(const StrokeSeries& series, double t1, double t2, const BarMotion& bar, double dt);

//! The standard error of sqrt(mean b_k^2) from the blocks b_k, as above (NaN below 2 blocks).
double block_standard_error(const std::vector<double>& blocks);

}  // namespace granmix::analysis
