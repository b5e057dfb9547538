// One /timeseries row (see timeseries_row.hpp).
#include "driver/timeseries_row.hpp"

#include <scene/input_error.hpp>

#include <cmath>
#include <stdexcept>

namespace granmix {

const std::vector<RunColumn>& run_columns() {
  static const std::vector<RunColumn> columns = {
      {"t", "s", [](const RunRowValues& r) { return r.engine.t; }},
      {"kinetic_energy", "J", [](const RunRowValues& r) { return r.energies.kinetic; }},
      {"rotational_energy", "J", [](const RunRowValues& r) { return r.energies.rotational; }},
      {"max_overlap_ratio", "1", [](const RunRowValues& r) { return r.engine.max_overlap_ratio; }},
      {"bar_x", "m", [](const RunRowValues& r) { return r.engine.bar_x; }},
      {"bar_position", "m", [](const RunRowValues& r) { return r.engine.bar_position; }},
      {"bar_force_x", "N", [](const RunRowValues& r) { return r.engine.bar_force_x; }},
      {"bar_stalled_steps", "1",
       [](const RunRowValues& r) { return static_cast<double>(r.stalled_since_previous_row); }},
  };
  return columns;
}

const std::vector<std::string>& timeseries_column_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const RunColumn& c : run_columns()) n.emplace_back(c.name);
    for (const std::string& c : analysis::state_columns()) n.push_back(c);
    return n;
  }();
  return names;
}

std::vector<double> timeseries_row(const EngineRowState& e, const BedEnergies& b, std::int64_t stalled_at_previous_row,
                                   const Snapshot& snap, const std::optional<analysis::AnalysisParams>& analysis,
                                   const analysis::PositionReference* reference) {
  const RunRowValues values{e, b, e.stalled_steps - stalled_at_previous_row};
  std::vector<double> row;
  row.reserve(timeseries_column_names().size());
  for (const RunColumn& c : run_columns()) row.push_back(c.value(values));
  if (analysis) {
    const std::vector<double> a =
        analysis::to_row(analysis::analyze_state(snap.x, snap.v, snap.r, snap.id, *analysis, reference));
    row.insert(row.end(), a.begin(), a.end());
  } else {
    row.resize(timeseries_column_names().size(), std::numeric_limits<double>::quiet_NaN());
  }
  return row;
}

namespace {
std::size_t run_column_index(const std::string& name) {
  const auto& c = run_columns();
  for (std::size_t k = 0; k < c.size(); ++k)
    if (name == c[k].name) return k;
  throw std::logic_error("timeseries_row: no run column " + name);
}
}  // namespace

double row_energy(const std::vector<double>& row) {
  static const std::size_t kinetic = run_column_index("kinetic_energy"),
                           rotational = run_column_index("rotational_energy");
  return row.size() > std::max(kinetic, rotational) ? row[kinetic] + row[rotational] : 0;
}

std::optional<analysis::AnalysisParams> row_analysis_params(const Scene& scene, const HostParticles& host,
                                                            std::ostream* log) {
  std::vector<double> radii(static_cast<std::size_t>(host.size()));
  for (int i = 0; i < host.size(); ++i) radii[static_cast<std::size_t>(i)] = host.radius(i);
  try {
    analysis::AnalysisParams a = analysis::analysis_params(scene, radii);
    // H_PB's columns cover the domain's footprint; a footprint of millions of particle
    // diameters (an absurd domain) would need gigabytes per row.
    double columns = 1;
    for (int k = 0; k < 2; ++k) columns *= std::max(1.0, std::floor((a.bed.hi[k] - a.bed.lo[k]) / a.bed.column));
    if (!(columns <= 1e7))
      throw std::invalid_argument("the domain's footprint is " + message_number(columns) +
                                  " H_PB columns of one largest diameter (at most 1e7)");
    return a;
  } catch (const std::invalid_argument& e) {
    if (log) *log << "note: no analysis columns for this scene (they hold NaN): " << e.what() << "\n";
    return std::nullopt;
  }
}

}  // namespace granmix
