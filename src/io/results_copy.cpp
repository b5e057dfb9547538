// The results copy of a run's output (see results_copy.hpp).
#include "io/results_copy.hpp"

#include "io/h5_util.hpp"
#include "io/io_error.hpp"
#include "io/layout.hpp"
#include "io/reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include <unistd.h>

namespace granmix {

namespace {

void write_compressed_column(hid_t group, const std::string& name, const std::vector<double>& values,
                             const std::string& path) {
  const std::string action = "cannot write /timeseries/" + name + " to";
  const hsize_t n = values.size();
  h5::Handle space(h5::check(H5Screate_simple(1, &n, nullptr), path, action), H5Sclose);
  h5::Handle dcpl(h5::check(H5Pcreate(H5P_DATASET_CREATE), path, action), H5Pclose);
  if (n > 0) {
    const hsize_t chunk = std::min<hsize_t>(n, 4096);
    h5::check_status(H5Pset_chunk(dcpl.get(), 1, &chunk), path, action);
    h5::check_status(H5Pset_shuffle(dcpl.get()), path, action);
    h5::check_status(H5Pset_deflate(dcpl.get(), 6), path, action);
  }
  h5::Handle d(
      h5::check(H5Dcreate2(group, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                path, action),
      H5Dclose);
  if (n > 0)
    h5::check_status(H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), path, action);
}

}  // namespace

void write_results_copy(const std::string& src, const std::string& dst, const ResultsCopyOptions& options) {
  h5::QuietErrors quiet;
  const RunAttributes attributes = read_run_attributes(src);
  const std::vector<std::string> columns = timeseries_columns(src);
  const std::vector<double> t = read_timeseries(src, "t");
  std::size_t stride = 1;
  if (t.size() >= 2 && t[1] > t[0] && options.row_interval > 0)
    stride = static_cast<std::size_t>(std::max(1.0, std::round(options.row_interval / (t[1] - t[0]))));
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < t.size(); i += stride) rows.push_back(i);
  if (!t.empty() && rows.back() != t.size() - 1) rows.push_back(t.size() - 1);

  // The snapshots nearest to the times asked for.
  std::set<std::size_t> keep;
  std::vector<std::pair<double, std::size_t>> snapshot_times;
  h5::Handle in = h5::open_file(src, H5F_ACC_RDONLY);
  if (h5::link_exists(in.get(), layout::kSnapshots) && !options.snapshot_times.empty()) {
    for (const std::size_t index : snapshot_indices(src)) {
      h5::Handle g = h5::open_group(in.get(), layout::snapshot_path(index), src);
      snapshot_times.emplace_back(h5::read_double_attribute(g.get(), "t", src, layout::snapshot_path(index)), index);
    }
    for (const double want : options.snapshot_times) {
      if (snapshot_times.empty()) break;
      const auto best = std::min_element(
          snapshot_times.begin(), snapshot_times.end(),
          [want](const auto& a, const auto& b) { return std::fabs(a.first - want) < std::fabs(b.first - want); });
      keep.insert(best->second);
    }
  }

  const std::string tmp = dst + ".tmp-" + std::to_string(::getpid());
  try {
    h5::Handle fapl = h5::file_access_list(tmp);
    h5::Handle out(h5::check(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), tmp, "cannot create"),
                   H5Fclose);
    const hid_t root = out.get();
    output_layout::write_root_attributes(root, attributes, tmp);

    h5::Handle lcpl(h5::check(H5Pcreate(H5P_LINK_CREATE), tmp, "cannot copy"), H5Pclose);
    h5::check_status(H5Pset_create_intermediate_group(lcpl.get(), 1), tmp, "cannot copy");
    if (h5::link_exists(in.get(), layout::kSummary))
      h5::check_status(H5Ocopy(in.get(), layout::kSummary, root, layout::kSummary, H5P_DEFAULT, lcpl.get()), tmp,
                       "cannot copy /summary into");
    {
      h5::Handle ts(output_layout::create_timeseries_group(root, tmp), H5Gclose);
      for (const std::string& c : columns) {
        const std::vector<double> all = read_timeseries(src, c);
        std::vector<double> kept;
        kept.reserve(rows.size());
        for (const std::size_t i : rows)
          if (i < all.size()) kept.push_back(all[i]);
        write_compressed_column(ts.get(), c, kept, tmp);
      }
      h5::write_int_attribute(ts.get(), "row_stride", static_cast<long long>(stride), tmp);
      h5::write_int_attribute(ts.get(), "rows_in_run", static_cast<long long>(t.size()), tmp);
    }
    for (const std::size_t index : keep) {
      const std::string p = layout::snapshot_path(index);
      h5::check_status(H5Ocopy(in.get(), p.c_str(), root, p.c_str(), H5P_DEFAULT, lcpl.get()), tmp,
                       "cannot copy " + p + " into");
    }
    h5::check_status(H5Fflush(root, H5F_SCOPE_GLOBAL), tmp, "cannot flush");
    if (out.reset() < 0) h5::fail(tmp, "cannot close");
    in.reset();
    std::filesystem::rename(tmp, dst);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
}

}  // namespace granmix
