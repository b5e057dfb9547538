// Offline analysis of an output file and its /analysis + /summary groups (see analyze_file.hpp).
#include "analysis/analyze_file.hpp"

#include "scene/scene.hpp"

#include <io/io_error.hpp>
#include <io/layout.hpp>
#include <io/reader.hpp>

#include <hdf5.h>

#include <algorithm>
#include <utility>

namespace granmix::analysis {

namespace {

constexpr const char* kAnalysisGroup = "analysis";
constexpr const char* kSummaryGroup = "summary";

// --- a few HDF5 C API helpers (granmix_io keeps its own internal; these are the writer's) ---

//! One HDF5 identifier, closed with its H5?close function at scope end.
class Id {
 public:
  Id(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  ~Id() {
    if (id_ >= 0) close_(id_);
  }
  hid_t get() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

//! Silences HDF5's own error printing while alive; failures become IoError instead.
class Quiet {
 public:
  Quiet() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~Quiet() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  Quiet(const Quiet&) = delete;
  Quiet& operator=(const Quiet&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

herr_t innermost_description(unsigned, const H5E_error2_t* e, void* out) {
  if (e->desc != nullptr && e->desc[0] != '\0') *static_cast<std::string*>(out) = e->desc;
  return 0;
}

[[noreturn]] void fail(const std::string& path, const std::string& action) {
  std::string reason = "unknown HDF5 error";
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, innermost_description, &reason);
  H5Eclear2(H5E_DEFAULT);
  throw IoError(path, action + " '" + path + "': " + reason);
}

hid_t check(hid_t id, const std::string& path, const std::string& action) {
  if (id < 0) fail(path, action);
  return id;
}

void check_status(herr_t status, const std::string& path, const std::string& action) {
  if (status < 0) fail(path, action);
}

bool has_link(hid_t loc, const char* name) {
  const htri_t exists = H5Lexists(loc, name, H5P_DEFAULT);
  if (exists < 0) H5Eclear2(H5E_DEFAULT);
  return exists > 0;
}

//! Opens path like granmix_io does (no file locking, so that h5py or ParaView may have it open).
hid_t open_file(const std::string& path, unsigned flags) {
  Id fapl(check(H5Pcreate(H5P_FILE_ACCESS), path, "cannot open"), H5Pclose);
#if (H5_VERS_MAJOR == 1 && H5_VERS_MINOR == 10 && H5_VERS_RELEASE >= 7) || H5_VERSION_GE(1, 12, 1)
  check_status(H5Pset_file_locking(fapl.get(), false, true), path, "cannot open");
#endif
  return check(H5Fopen(path.c_str(), flags, fapl.get()), path, "cannot open HDF5 file");
}

herr_t collect_snapshot_index(hid_t, const char* name, const H5L_info_t*, void* out) {
  const long long index = layout::parse_snapshot_name(name);
  if (index >= 0) static_cast<std::vector<std::size_t>*>(out)->push_back(static_cast<std::size_t>(index));
  return 0;
}

//! Indices of the /snapshots groups, increasing (a group deleted by hand leaves a gap, which
//! is why the indices are listed rather than counted).
std::vector<std::size_t> snapshot_indices(const std::string& path) {
  Quiet quiet;
  Id file(open_file(path, H5F_ACC_RDONLY), H5Fclose);
  if (!has_link(file.get(), layout::kSnapshots)) throw IoError(path, "no /snapshots group in '" + path + "'");
  Id group(check(H5Gopen2(file.get(), layout::kSnapshots, H5P_DEFAULT), path, "cannot open /snapshots in"), H5Gclose);
  std::vector<std::size_t> indices;
  hsize_t at = 0;
  check_status(H5Literate(group.get(), H5_INDEX_NAME, H5_ITER_INC, &at, collect_snapshot_index, &indices), path,
               "cannot list /snapshots in");
  std::sort(indices.begin(), indices.end());
  return indices;
}

//! Creates (replacing one of the same name) a numeric attribute: scalar for count 1, else 1-D.
void write_attribute(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type, const void* values,
                     hsize_t count, const std::string& path) {
  const std::string action = "cannot write attribute " + name + " to";
  if (H5Aexists(loc, name.c_str()) > 0) check_status(H5Adelete(loc, name.c_str()), path, action);
  Id space(check(count == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &count, nullptr), path, action), H5Sclose);
  Id attr(check(H5Acreate2(loc, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT), path, action),
          H5Aclose);
  check_status(H5Awrite(attr.get(), mem_type, values), path, action);
}

void write_string_attribute(hid_t loc, const std::string& name, const std::string& value, const std::string& path) {
  const std::string action = "cannot write attribute " + name + " to";
  Id type(check(H5Tcopy(H5T_C_S1), path, action), H5Tclose);
  check_status(H5Tset_size(type.get(), H5T_VARIABLE), path, action);
  check_status(H5Tset_cset(type.get(), H5T_CSET_UTF8), path, action);
  Id space(check(H5Screate(H5S_SCALAR), path, action), H5Sclose);
  Id attr(check(H5Acreate2(loc, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), path, action),
          H5Aclose);
  const char* text = value.c_str();
  check_status(H5Awrite(attr.get(), type.get(), &text), path, action);
}

void write_column(hid_t group, const std::string& name, const std::vector<double>& values, const char* units,
                  const std::string& path) {
  const std::string action = "cannot write /analysis/" + name + " to";
  const hsize_t n = values.size();
  Id space(check(H5Screate_simple(1, &n, nullptr), path, action), H5Sclose);
  Id dset(check(H5Dcreate2(group, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                path, action),
          H5Dclose);
  if (n > 0) check_status(H5Dwrite(dset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), path, action);
  write_string_attribute(dset.get(), "units", units, path);
}

}  // namespace

void AnalysisSeries::push(double time, const StateAnalysis& row) {
  t.push_back(time);
  Pi.push_back(row.Pi);
  Pi_x.push_back(row.Pi_x);
  Pi_y.push_back(row.Pi_y);
  Pi_z.push_back(row.Pi_z);
  Y_small.push_back(row.Y_small);
  Y_large.push_back(row.Y_large);
  Y_all.push_back(row.Y_all);
  H_PB.push_back(row.H_PB);
}

AnalysisResult analyze_file(const std::string& path, std::optional<std::array<double, 2>> window,
                            std::optional<double> rv) {
  const Scene scene = parse_scene(read_root_string_attribute(path, "scene"), {}, path + ":/scene");
  const std::vector<std::size_t> indices = snapshot_indices(path);
  if (indices.empty()) throw IoError(path, "no snapshot to analyse in '" + path + "'");

  AnalysisResult result;
  result.window = window.value_or(scene.analysis.window);
  for (std::size_t k = 0; k < indices.size(); ++k) {
    const Snapshot s = read_snapshot(path, indices[k]);
    if (k == 0) {
      result.params = analysis_params(scene, s.r);
      if (rv) result.params.rv = *rv;
    }
    result.series.push(s.t, analyze_state(s.x, s.v, s.r, result.params));
  }
  const AnalysisSeries& a = result.series;
  result.summary = time_averaged(a.t, a.Pi_x, a.Pi_y, a.Pi_z, result.window[0], result.window[1]);
  return result;
}

void write_analysis(const std::string& path, const AnalysisResult& result) {
  Quiet quiet;
  Id file(open_file(path, H5F_ACC_RDWR), H5Fclose);
  // /analysis is entirely ours: replace it, so a shorter rerun leaves no stale rows.
  if (has_link(file.get(), kAnalysisGroup)) {
    check_status(H5Ldelete(file.get(), kAnalysisGroup, H5P_DEFAULT), path, "cannot replace /analysis in");
  }
  {
    Id group(check(H5Gcreate2(file.get(), kAnalysisGroup, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), path,
                   "cannot create /analysis in"),
             H5Gclose);
    const AnalysisSeries& s = result.series;
    const std::pair<const char*, const std::vector<double>*> columns[] = {
        {"t", &s.t}, {"Pi", &s.Pi}, {"Pi_x", &s.Pi_x}, {"Pi_y", &s.Pi_y}, {"Pi_z", &s.Pi_z},
        {"Y_small", &s.Y_small}, {"Y_large", &s.Y_large}, {"Y_all", &s.Y_all}, {"H_PB", &s.H_PB}};
    for (const auto& [name, values] : columns) {
      const std::string n(name);
      const char* units = n == "t" ? "s" : n == "H_PB" ? "m" : n[0] == 'Y' ? "1" : "m/s";
      write_column(group.get(), n, *values, units, path);
    }
  }
  {
    Id group(has_link(file.get(), kSummaryGroup)
                 ? check(H5Gopen2(file.get(), kSummaryGroup, H5P_DEFAULT), path, "cannot open /summary in")
                 : check(H5Gcreate2(file.get(), kSummaryGroup, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), path,
                         "cannot create /summary in"),
             H5Gclose);
    // Beside the run's own P_B (P_B, t1, ... from /timeseries), never over it.
    const TimeAverage& p = result.summary;
    const std::pair<const char*, const double*> scalars[] = {
        {"P_B", &p.P_B}, {"P_B_x", &p.P_B_x}, {"P_B_y", &p.P_B_y}, {"P_B_z", &p.P_B_z},
        {"t1", &p.t1},   {"t2", &p.t2},       {"rv", &result.params.rv}};
    for (const auto& [name, value] : scalars) {
      write_attribute(group.get(), std::string(name) + kSnapshotSuffix, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, value, 1, path);
    }
    write_attribute(group.get(), std::string("window") + kSnapshotSuffix, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                    result.window.data(), 2, path);
    const long long samples = static_cast<long long>(p.samples);
    write_attribute(group.get(), std::string("samples") + kSnapshotSuffix, H5T_STD_I64LE, H5T_NATIVE_LLONG, &samples, 1,
                    path);
  }
  check_status(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), path, "cannot flush");
}

}  // namespace granmix::analysis
