#include <io/reader.hpp>

#include <io/h5_util.hpp>
#include <io/layout.hpp>
#include <io/snapshot_h5.hpp>

namespace granmix {

namespace {

struct OpenSnapshots {
  h5::Handle file, group;
};

OpenSnapshots open_snapshots(const std::string& path) {
  OpenSnapshots s;
  s.file = h5::open_file(path, H5F_ACC_RDONLY);
  s.group = h5::open_group(s.file.get(), layout::kSnapshots, path);
  return s;
}

}  // namespace

std::size_t count_snapshots(const std::string& path) {
  h5::QuietErrors quiet;
  OpenSnapshots s = open_snapshots(path);
  return h5::snapshot_indices(s.group.get(), path).size();
}

std::vector<std::size_t> snapshot_indices(const std::string& path) {
  h5::QuietErrors quiet;
  h5::Handle file = h5::open_file(path, H5F_ACC_RDONLY);
  if (!h5::link_exists(file.get(), layout::kSnapshots)) throw IoError(path, "no /snapshots group in '" + path + "'");
  h5::Handle group = h5::open_group(file.get(), layout::kSnapshots, path);
  return h5::snapshot_indices(group.get(), path);
}

Snapshot read_snapshot(const std::string& path, std::size_t index) {
  h5::QuietErrors quiet;
  OpenSnapshots s = open_snapshots(path);
  return h5::read_snapshot_group(s.group.get(), index, path);
}

Snapshot read_last_snapshot(const std::string& path) {
  h5::QuietErrors quiet;
  OpenSnapshots s = open_snapshots(path);
  const std::vector<std::size_t> indices = h5::snapshot_indices(s.group.get(), path);
  if (indices.empty()) h5::fail_with(path, "no snapshot in", "/snapshots is empty");
  return h5::read_snapshot_group(s.group.get(), indices.back(), path);
}

std::vector<std::string> timeseries_columns(const std::string& path) {
  h5::QuietErrors quiet;
  h5::Handle file = h5::open_file(path, H5F_ACC_RDONLY);
  h5::Handle group = h5::open_group(file.get(), layout::kTimeseries, path);
  return h5::link_names(group.get(), path);
}

std::vector<double> read_timeseries(const std::string& path, const std::string& name) {
  h5::QuietErrors quiet;
  h5::Handle file = h5::open_file(path, H5F_ACC_RDONLY);
  h5::Handle group = h5::open_group(file.get(), layout::kTimeseries, path);
  const std::string what = std::string("/") + layout::kTimeseries + "/" + name;
  if (!h5::link_exists(group.get(), name)) h5::fail_with(path, "missing timeseries " + what + " in", "no such dataset");
  h5::Handle dset = h5::open_dataset(group.get(), name, path);
  const std::vector<hsize_t> dims = h5::dataset_dims(dset.get(), path, what);
  if (dims.size() != 1) h5::fail_with(path, "wrong shape of " + what + " in", "expected one dimension");
  if (h5::dataset_class(dset.get(), path, what) != H5T_FLOAT)
    h5::fail_with(path, "wrong type of " + what + " in", "expected floats");
  std::vector<double> values(dims[0]);
  if (!values.empty()) {
    h5::check_status(H5Dread(dset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), path,
                     "cannot read " + what + " in");
  }
  return values;
}

std::string read_root_string_attribute(const std::string& path, const std::string& name) {
  h5::QuietErrors quiet;
  h5::Handle file = h5::open_file(path, H5F_ACC_RDONLY);
  return h5::read_string_attribute(file.get(), name, path, "/");
}

RunAttributes read_run_attributes(const std::string& path) {
  h5::QuietErrors quiet;
  h5::Handle file = h5::open_file(path, H5F_ACC_RDONLY);
  const hid_t root = file.get();
  RunAttributes a;
  a.scene = h5::read_string_attribute(root, "scene", path, "/");
  a.version = h5::read_string_attribute(root, layout::kVersionAttribute, path, "/");
  a.backend = h5::read_string_attribute(root, "backend", path, "/");
  a.threads = static_cast<int>(h5::read_int_attribute(root, "threads", path, "/"));
  a.dt = h5::read_double_attribute(root, "dt", path, "/");
  return a;
}

}  // namespace granmix
