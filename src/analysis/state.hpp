#pragma once
//! All the per-state measures in one call, for the offline analysis (analyze_file) and for a
//! run loop that records them as /timeseries columns at every time-series row:
//!
//!   const auto params = analysis::analysis_params(scene, radii);
//!   for (const auto& c : analysis::state_columns()) out.add_column(c);   // once
//!   ... row += analysis::to_row(analysis::analyze_state(x, v, r, id, params, &reference));
//!
//! x, v (3 per particle, row-major), r and id are host arrays, e.g. a Snapshot's fields.
//! The measures: the paper's Pi (mixing.hpp), <Y> and H_PB (segregation.hpp), and the mixing
//! indices of the field beside them: Lacey's (lacey.hpp), the nearest-neighbour index
//! (nearest_neighbour.hpp) and Doucet's eigenvalue method (doucet.hpp). An index that the
//! parameters turn off is not computed and reads NaN.
#include "analysis/doucet.hpp"
#include "analysis/lacey.hpp"
#include "analysis/segregation.hpp"
#include "analysis/size_classes.hpp"

#include <cstdint>
#include <limits>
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

  // The mixing indices (the scene's [analysis] keys of the same names): which are computed. Off
  // unless set (Lacey needs its box): analysis_params sets them from the scene, where they are on.
  bool lacey = false, nearest_neighbour = false, doucet = false;
  ClassSplit classes = ClassSplit::median;  //!< the two classes of Lacey's and the nearest-neighbour index
  LaceyParams lacey_params;                 //!< the box, the cell edge [m], the fraction, the least count
  int neighbours = 12;                      //!< k of the nearest-neighbour index
};

//! Parameters from a scene: rv = analysis.rv; radius range = particles.radius_min/max, or,
//! for a bed read from a CSV file (the scene's range unused, 0), the min/max of `radii`; up
//! axis opposite to gravity (y when gravity is zero); floor and footprint from the domain;
//! column edge 2 r_max; the mixing indices from analysis.lacey ... analysis.doucet, Lacey's box
//! the domain and its cell edge analysis.lacey_cell largest diameters (2 r_max). Throws
//! std::invalid_argument when gravity points up its dominant axis or no radius range is known.
AnalysisParams analysis_params(const Scene& scene, const std::vector<double>& radii);

//! One row of measures (their names, units and order: state_measures()).
struct StateAnalysis {
  static constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

  double Pi = 0, Pi_x = 0, Pi_y = 0, Pi_z = 0;  //!< [m/s]
  double Y_small = 0, Y_large = 0, Y_all = 0;   //!< (<y> - floor) / H_PB; NaN for an empty class
  double H_PB = 0;                              //!< [m], measured from the floor
  // The mixing indices (NaN where turned off or undefined).
  double Lacey = kNoValue;  //!< Lacey's M: 0 segregated, 1 random
  double NNM = kNoValue;    //!< the nearest-neighbour index: 0 segregated, 1 random
  //! Doucet's radius correlation: the largest eigenvalue (0 mixed) and its direction in space.
  double Doucet_radius = kNoValue, Doucet_radius_dx = kNoValue, Doucet_radius_dy = kNoValue,
         Doucet_radius_dz = kNoValue;
  //! Doucet's correlation with the t = 0 positions: the largest eigenvalue (about 1 at t = 0, 0 mixed)
  //! and its direction among the initial coordinates.
  double Doucet_position = kNoValue, Doucet_position_dx = kNoValue, Doucet_position_dy = kNoValue,
         Doucet_position_dz = kNoValue;
};

//! Heights are measured from the floor along the up axis, so with the paper's floor at y = 0
//! Y = <y> / H_PB exactly as printed. id: the particles' ids (unique), which fix the order of
//! the mixing indices' sums (they do not depend on the storage order); reference: the t = 0
//! positions for Doucet_position (none: it reads NaN). Throws as mixing_parameters, bed_height,
//! lacey_index, nearest_neighbour_index and doucet_radius.
StateAnalysis analyze_state(const std::vector<double>& x, const std::vector<double>& v, const std::vector<double>& r,
                            const std::vector<std::int64_t>& id, const AnalysisParams& params,
                            const PositionReference* reference = nullptr);

//! The same with the storage index as the id and no position reference.
StateAnalysis analyze_state(const std::vector<double>& x, const std::vector<double>& v, const std::vector<double>& r,
                            const AnalysisParams& params);

//! One measure of a state: its column name (in /timeseries and /analysis), its unit and its
//! member. state_measures() is the one list of them, in column order: the column names, a row's
//! values, a series' columns and the /analysis writer all walk it, so a new measure is a member
//! of StateAnalysis, its computation in analyze_state and one line of the list.
struct StateMeasure {
  using Member = double StateAnalysis::*;
  const char* name;
  const char* unit;
  Member member;
};
const std::vector<StateMeasure>& state_measures();

//! The measures' names, in order: {"Pi", "Pi_x", "Pi_y", "Pi_z", "Y_small", "Y_large", "Y_all",
//! "H_PB", "Lacey", "NNM", "Doucet_radius", "Doucet_radius_dx", "Doucet_radius_dy",
//! "Doucet_radius_dz", "Doucet_position", "Doucet_position_dx", "Doucet_position_dy",
//! "Doucet_position_dz"}.
const std::vector<std::string>& state_columns();
//! The row's values in state_columns() order.
std::vector<double> to_row(const StateAnalysis& row);

}  // namespace granmix::analysis
