// Cutting an output back to a checkpoint (see output_truncation.hpp).
#include <io/output_truncation.hpp>

#include <io/h5_util.hpp>
#include <io/layout.hpp>
#include <io/snapshot_h5.hpp>

#include <algorithm>
#include <cstring>

namespace granmix {

void truncate_output_for_restart(const std::string& path, std::int64_t rows, std::int64_t snapshots,
                                 const std::vector<std::string>& names, const std::vector<double>& last_row,
                                 const std::string& scene) {
  h5::QuietErrors quiet;
  if (rows < 1 || names.size() != last_row.size()) h5::fail_with(path, "cannot continue", "bad checkpoint row");
  h5::Handle file = h5::open_file(path, H5F_ACC_RDWR);
  const hid_t root = file.get();
  const std::string action = "cannot continue";
  if (!h5::attribute_exists(root, layout::kVersionAttribute))
    h5::fail_with(path, action, "not a granmix output file (no granmix_version attribute)");
  // Everything is checked before anything changes: a refused file stays as it was.
  h5::Handle timeseries = h5::open_group(root, layout::kTimeseries, path);
  const hsize_t keep = static_cast<hsize_t>(rows);
  std::vector<h5::Handle> columns;
  const std::vector<std::string> present = h5::link_names(timeseries.get(), path);
  for (const std::string& name : names)
    if (std::find(present.begin(), present.end(), name) == present.end())
      h5::fail_with(path, action, "it has no /timeseries/" + name + " column");
  for (const std::string& name : present) {
    h5::Handle dset = h5::open_dataset(timeseries.get(), name, path);
    const std::vector<hsize_t> dims = h5::dataset_dims(dset.get(), path, "/timeseries/" + name);
    if (dims.size() != 1) h5::fail_with(path, action, "/timeseries/" + name + " is not 1-D");
    if (dims[0] < keep)
      h5::fail_with(path, action,
                    "/timeseries/" + name + " has " + std::to_string(dims[0]) + " rows, the checkpoint follows row " +
                        std::to_string(rows) + " (not the output this checkpoint belongs to?)");
    const auto at_name = std::find(names.begin(), names.end(), name);
    if (at_name != names.end()) {
      // The checkpoint's row must be in the file: the file is the run's own.
      const double expected = last_row[static_cast<std::size_t>(at_name - names.begin())];
      h5::Handle space(h5::check(H5Dget_space(dset.get()), path, action), H5Sclose);
      const hsize_t at = keep - 1, one = 1;
      h5::check_status(H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, &at, nullptr, &one, nullptr), path, action);
      h5::Handle memory(h5::check(H5Screate_simple(1, &one, nullptr), path, action), H5Sclose);
      double value = 0;
      h5::check_status(H5Dread(dset.get(), H5T_NATIVE_DOUBLE, memory.get(), space.get(), H5P_DEFAULT, &value), path,
                       action);
      if (std::memcmp(&value, &expected, sizeof value) != 0)
        h5::fail_with(path, action,
                      "/timeseries/" + name + " row " + std::to_string(rows - 1) + " is " + std::to_string(value) +
                          ", the checkpoint's row has " + std::to_string(expected) +
                          " (not the output this checkpoint belongs to?)");
    }
    columns.push_back(std::move(dset));
  }
  if (columns.empty()) h5::fail_with(path, action, "/timeseries has no columns");
  h5::Handle snapshot_group = h5::open_group(root, layout::kSnapshots, path);
  std::int64_t kept = 0;
  std::vector<std::string> extra;
  for (const std::size_t index : h5::snapshot_indices(snapshot_group.get(), path)) {
    if (static_cast<std::int64_t>(index) < snapshots)
      ++kept;
    else
      extra.push_back(layout::snapshot_name(index));
  }
  if (kept != snapshots)
    h5::fail_with(path, action,
                  "it holds " + std::to_string(kept) + " of the " + std::to_string(snapshots) +
                      " snapshots written before the checkpoint");

  for (const h5::Handle& dset : columns)
    h5::check_status(H5Dset_extent(dset.get(), &keep), path, "cannot truncate /timeseries in");
  for (const std::string& name : extra)
    h5::check_status(H5Ldelete(snapshot_group.get(), name.c_str(), H5P_DEFAULT), path,
                     "cannot delete snapshot " + name + " in");
  h5::write_string_attribute(root, "scene", scene, path);
  // The run's results are those of its end, which the restart writes anew: a /summary of an
  // earlier end (a finished run continued to a longer duration) must not pass for them.
  if (h5::link_exists(root, layout::kSummary))
    h5::check_status(H5Ldelete(root, layout::kSummary, H5P_DEFAULT), path, "cannot delete /summary in");
  columns.clear();
  timeseries.reset();
  snapshot_group.reset();
  h5::check_status(H5Fflush(root, H5F_SCOPE_GLOBAL), path, "cannot flush");
  if (file.reset() < 0) h5::fail(path, "cannot close");
}

}  // namespace granmix
