// P_B of a finished run and `granmix analyze` (see run_analysis.hpp).
#include "driver/run_analysis.hpp"

#include <analysis/mixing.hpp>
#include <io/h5_util.hpp>
#include <io/reader.hpp>
#include <scene/scene.hpp>

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <stdexcept>

namespace granmix {

namespace {

constexpr const char* kSummary = "summary";

//! A 1-D float64 attribute, replacing one of the same name.
void write_double_array_attribute(hid_t loc, const std::string& name, const double* values, hsize_t count,
                                  const std::string& path) {
  const std::string action = "cannot write attribute " + name + " to";
  if (h5::attribute_exists(loc, name)) h5::check_status(H5Adelete(loc, name.c_str()), path, action);
  h5::Handle space(h5::check(H5Screate_simple(1, &count, nullptr), path, action), H5Sclose);
  h5::Handle attr(h5::check(H5Acreate2(loc, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), path,
                            action),
                  H5Aclose);
  h5::check_status(H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, values), path, action);
}

h5::Handle open_or_create_summary(hid_t file, const std::string& path) {
  if (h5::link_exists(file, kSummary)) return h5::open_group(file, kSummary, path);
  return h5::Handle(h5::check(H5Gcreate2(file, kSummary, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), path,
                              "cannot create /summary in"),
                    H5Gclose);
}

void write_summary(const std::string& path, const analysis::TimeAverage& p, const std::array<double, 2>& window,
                   const char* source) {
  h5::QuietErrors quiet;
  h5::Handle file = h5::open_file(path, H5F_ACC_RDWR);
  h5::Handle group = open_or_create_summary(file.get(), path);
  const std::pair<const char*, double> scalars[] = {{"P_B", p.P_B},     {"P_B_x", p.P_B_x}, {"P_B_y", p.P_B_y},
                                                    {"P_B_z", p.P_B_z}, {"t1", p.t1},       {"t2", p.t2}};
  for (const auto& [name, value] : scalars) h5::write_double_attribute(group.get(), name, value, path);
  write_double_array_attribute(group.get(), "window", window.data(), 2, path);
  h5::write_int_attribute(group.get(), "samples", static_cast<long long>(p.samples), path);
  h5::write_string_attribute(group.get(), "source", source, path);
  group.reset();
  h5::check_status(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), path, "cannot flush");
  if (file.reset() < 0) h5::fail(path, "cannot close");
}

void set_source(const std::string& path, const char* source) {
  h5::QuietErrors quiet;
  h5::Handle file = h5::open_file(path, H5F_ACC_RDWR);
  h5::Handle group = open_or_create_summary(file.get(), path);
  h5::write_string_attribute(group.get(), "source", source, path);
  group.reset();
  if (file.reset() < 0) h5::fail(path, "cannot close");
}

}  // namespace

std::optional<analysis::TimeAverage> write_timeseries_summary(const std::string& path, const Scene& scene,
                                                              std::string* note) {
  const std::vector<double> t = read_timeseries(path, "t");
  const std::vector<double> px = read_timeseries(path, "Pi_x"), py = read_timeseries(path, "Pi_y"),
                            pz = read_timeseries(path, "Pi_z");
  auto skip = [note](const std::string& why) {
    if (note) *note = "no /summary: " + why;
    return std::nullopt;
  };
  for (const auto* column : {&px, &py, &pz})
    for (double value : *column)
      if (!std::isfinite(value)) return skip("the Pi columns hold NaN (no analysis for this scene)");
  if (t.size() < 2) return skip("fewer than 2 time-series rows");
  const std::array<double, 2> window = scene.analysis.window;
  // Clipped to the rows: time_averaged clips too, but needs 2 samples inside the window.
  const double t1 = std::max(window[0], t.front()), t2 = std::min(window[1], t.back());
  if (!(t2 > t1)) return skip("analysis.window does not overlap the run's time");
  analysis::TimeAverage p;
  try {
    p = analysis::time_averaged(t, px, py, pz, t1, t2);
  } catch (const std::invalid_argument& e) {
    return skip(e.what());
  }
  write_summary(path, p, window, "timeseries");
  return p;
}

int analyze_job(const AnalyzeOptions& o, std::ostream& out) {
  if (o.window) {
    const auto& w = *o.window;
    if (!std::isfinite(w[0]) || !std::isfinite(w[1]) || w[0] < 0 || !(w[1] > w[0]))
      throw InputError("analyze", "granmix analyze: --window T1 T2 needs finite 0 <= T1 < T2");
  }
  if (o.rv && (!std::isfinite(*o.rv) || !(*o.rv > 0)))
    throw InputError("analyze", "granmix analyze: --rv must be a finite length > 0 [m]");
  analysis::AnalysisResult r;
  try {
    r = analysis::analyze_file(o.file, o.window, o.rv);
  } catch (const IoError& e) {
    throw InputError("analyze", std::string("granmix analyze: ") + e.what());
  } catch (const InputError& e) {
    throw InputError("analyze", "granmix analyze: " + o.file + ": the stored scene: " + e.what());
  } catch (const std::invalid_argument& e) {
    throw InputError("analyze", "granmix analyze: " + o.file + ": " + e.what());
  }
  analysis::write_analysis(o.file, r);
  set_source(o.file, "snapshots");

  const auto& s = r.series;
  const auto& p = r.summary;
  char line[256];
  out << "granmix analyze " << o.file << ": " << s.size() << " snapshots, R_V = " << r.params.rv << " m\n";
  std::snprintf(line, sizeof line, "  window [%g, %g] s requested, [%g, %g] s used (%zu snapshots)\n", r.window[0],
                r.window[1], p.t1, p.t2, p.samples);
  out << line;
  std::snprintf(line, sizeof line, "  P_B = %.4f cm/s   (x %.4f, y %.4f, z %.4f cm/s)\n", 100 * p.P_B, 100 * p.P_B_x,
                100 * p.P_B_y, 100 * p.P_B_z);
  out << line;
  std::snprintf(line, sizeof line, "  %10s %11s %9s %9s %9s %10s\n", "t [s]", "Pi [cm/s]", "Y_small", "Y_large",
                "Y_all", "H_PB [m]");
  out << line;
  for (std::size_t i = 0; i < s.size(); ++i) {
    std::snprintf(line, sizeof line, "  %10.4g %11.4f %9.4f %9.4f %9.4f %10.5f\n", s.t[i], 100 * s.Pi[i], s.Y_small[i],
                  s.Y_large[i], s.Y_all[i], s.H_PB[i]);
    out << line;
  }
  out << "wrote /analysis and /summary to " << o.file << "\n";
  return 0;
}

}  // namespace granmix
