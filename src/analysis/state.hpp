#pragma once
//! All the per-state measures in one call, for the offline analysis (analyze_file) and for a
//! run loop that records them as /timeseries columns at every time-series row:
//!
//!   const auto params = analysis::analysis_params(scene, radii);
//!   for (const auto& c : analysis::state_columns()) out.add_column(c);   // once
//!   ... row += analysis::to_row(analysis::analyze_state(x, v, r, params));
//!
//! x, v (3 per particle, row-major) and r are host arrays, e.g. a Snapshot's fields.
#include "analysis/segregation.hpp"

#include <string>
#include <vector>

namespace granmix {
struct Scene;
}

namespace granmix::analysis {

struct AnalysisParams {
  double rv = 0.03;                       //!< R_V [m]
  double radius_min = 0, radius_max = 0;  //!< the radius range the classes are cut from [m]
  double class_fraction = 0.2;            //!< small / large = lowest / highest fraction of the range
  BedFootprint bed;                       //!< H_PB columns, up axis and floor
};

//! Parameters from a scene: rv = analysis.rv; radius range = particles.radius_min/max, or,
//! for a bed read from a CSV file (the scene's range unused, 0), the min/max of `radii`; up
//! axis opposite to gravity (y when gravity is zero); floor and footprint from the domain;
//! column edge 2 r_max. Throws std::invalid_argument when gravity points up its dominant axis
//! or no radius range is known.
AnalysisParams analysis_params(const Scene& scene, const std::vector<double>& radii);

//! One row of measures (their names, units and order: state_measures()).
struct StateAnalysis {
  double Pi = 0, Pi_x = 0, Pi_y = 0, Pi_z = 0;  //!< [m/s]
  double Y_small = 0, Y_large = 0, Y_all = 0;   //!< (<y> - floor) / H_PB; NaN for an empty class
  double H_PB = 0;                              //!< [m], measured from the floor
};

//! Heights are measured from the floor along the up axis, so with the paper's floor at y = 0
//! Y = <y> / H_PB exactly as printed. Throws as mixing_parameters and bed_height.
StateAnalysis analyze_state(const std::vector<double>& x, const std::vector<double>& v, const std::vector<double>& r,
                            const AnalysisParams& params);

//! One measure of a state: its column name (in /timeseries and /analysis), its unit and its
//! member. state_measures() is the one list of them, in column order: the column names, a row's
//! values, a series' columns and the /analysis writer all walk it, so a new measure is a member
//! of StateAnalysis, its computation in analyze_state and one line of the list.
struct StateMeasure {
  const char* name;
  const char* unit;
  double StateAnalysis::*member;
};
const std::vector<StateMeasure>& state_measures();

//! The measures' names, in order: {"Pi", "Pi_x", "Pi_y", "Pi_z", "Y_small", "Y_large", "Y_all",
//! "H_PB"}.
const std::vector<std::string>& state_columns();
//! The row's values in state_columns() order.
std::vector<double> to_row(const StateAnalysis& row);

}  // namespace granmix::analysis
