#include <io/snapshot_h5.hpp>

#include <io/layout.hpp>

#include <algorithm>

namespace granmix::h5 {

void write_snapshot_group(hid_t snapshots, std::size_t index, const Snapshot& snap, const std::string& path) {
  const std::string name = layout::snapshot_name(index);
  const std::string action = "cannot write snapshot " + name + " to";
  Handle group(check(H5Gcreate_anon(snapshots, H5P_DEFAULT, H5P_DEFAULT), path, action), H5Gclose);
  const hsize_t n = snap.size();
  const std::vector<hsize_t> vec{n, 3}, scalar{n};
  write_dataset(group.get(), "x", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, vec, snap.x.data(), path);
  write_dataset(group.get(), "v", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, vec, snap.v.data(), path);
  write_dataset(group.get(), "w", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, vec, snap.w.data(), path);
  write_dataset(group.get(), "r", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, scalar, snap.r.data(), path);
  write_dataset(group.get(), "id", H5T_STD_I64LE, H5T_NATIVE_INT64, scalar, snap.id.data(), path);
  write_double_attribute(group.get(), "t", snap.t, path);
  const std::pair<const char*, const std::optional<AlignedBox>*> boxes[] = {{"box", &snap.box}, {"bar", &snap.bar}};
  for (const auto& [prefix, box] : boxes) {
    if (!*box) continue;
    write_double_array_attribute(group.get(), std::string(prefix) + "_lo", (*box)->lo.data(), 3, path);
    write_double_array_attribute(group.get(), std::string(prefix) + "_hi", (*box)->hi.data(), 3, path);
  }
  check_status(H5Olink(group.get(), snapshots, name.c_str(), H5P_DEFAULT, H5P_DEFAULT), path, action);
}

namespace {

//! Reads a float64 (n) or (n, 3) dataset after checking its shape and type class.
std::vector<double> read_field(hid_t group, const char* field, std::size_t n, bool vector, const std::string& where,
                               const std::string& path) {
  Handle dset = open_dataset(group, field, path);
  const std::string what = where + "/" + field;
  const std::vector<hsize_t> dims = dataset_dims(dset.get(), path, what);
  const std::vector<hsize_t> expected = vector ? std::vector<hsize_t>{n, 3} : std::vector<hsize_t>{n};
  if (dims != expected) {
    fail_with(path, "wrong shape of " + what + " in",
              vector ? "expected " + std::to_string(n) + " x 3" : "expected " + std::to_string(n) + " values");
  }
  if (dataset_class(dset.get(), path, what) != H5T_FLOAT)
    fail_with(path, "wrong type of " + what + " in", "expected floats");
  std::vector<double> values(vector ? 3 * n : n);
  if (!values.empty()) {
    check_status(H5Dread(dset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), path,
                 "cannot read " + what + " in");
  }
  return values;
}

//! The optional box PREFIX_lo, PREFIX_hi of a snapshot group (nothing when absent).
std::optional<AlignedBox> read_box(hid_t group, const std::string& prefix, const std::string& where,
                                   const std::string& path) {
  if (!attribute_exists(group, prefix + "_lo") && !attribute_exists(group, prefix + "_hi")) return std::nullopt;
  AlignedBox b;
  const std::vector<double> lo = read_double_array_attribute(group, prefix + "_lo", 3, path, where);
  const std::vector<double> hi = read_double_array_attribute(group, prefix + "_hi", 3, path, where);
  std::copy(lo.begin(), lo.end(), b.lo.begin());
  std::copy(hi.begin(), hi.end(), b.hi.begin());
  return b;
}

}  // namespace

Snapshot read_snapshot_group(hid_t snapshots, std::size_t index, const std::string& path) {
  const std::string name = layout::snapshot_name(index);
  const std::string where = layout::snapshot_path(index);
  if (!link_exists(snapshots, name)) fail_with(path, "missing snapshot " + where + " in", "no such group");
  Handle group = open_group(snapshots, name, path);

  Snapshot snap;
  snap.t = read_double_attribute(group.get(), "t", path, where);
  {
    Handle dset = open_dataset(group.get(), "id", path);
    const std::vector<hsize_t> dims = dataset_dims(dset.get(), path, where + "/id");
    if (dims.size() != 1) fail_with(path, "wrong shape of " + where + "/id in", "expected one dimension");
    if (dataset_class(dset.get(), path, where + "/id") != H5T_INTEGER) {
      fail_with(path, "wrong type of " + where + "/id in", "expected integers");
    }
    snap.id.resize(dims[0]);
    if (!snap.id.empty()) {
      check_status(H5Dread(dset.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, snap.id.data()), path,
                   "cannot read " + where + "/id in");
    }
  }
  const std::size_t n = snap.id.size();
  snap.x = read_field(group.get(), "x", n, true, where, path);
  snap.v = read_field(group.get(), "v", n, true, where, path);
  snap.w = read_field(group.get(), "w", n, true, where, path);
  snap.r = read_field(group.get(), "r", n, false, where, path);
  snap.box = read_box(group.get(), "box", where, path);
  snap.bar = read_box(group.get(), "bar", where, path);
  return snap;
}

std::vector<std::size_t> snapshot_indices(hid_t snapshots, const std::string& path) {
  std::vector<std::size_t> indices;
  for (const std::string& name : link_names(snapshots, path)) {
    const long long index = layout::parse_snapshot_name(name);
    if (index >= 0) indices.push_back(static_cast<std::size_t>(index));
  }
  std::sort(indices.begin(), indices.end());
  return indices;
}

std::vector<XdmfSnapshot> list_snapshots(hid_t snapshots, const std::string& path) {
  std::vector<XdmfSnapshot> list;
  for (std::size_t index : snapshot_indices(snapshots, path)) {
    const std::string where = layout::snapshot_path(index);
    Handle group = open_group(snapshots, layout::snapshot_name(index), path);
    Handle id = open_dataset(group.get(), "id", path);
    const std::vector<hsize_t> dims = dataset_dims(id.get(), path, where + "/id");
    if (dims.size() != 1) fail_with(path, "wrong shape of " + where + "/id in", "expected one dimension");
    list.push_back({index, read_double_attribute(group.get(), "t", path, where), static_cast<std::size_t>(dims[0]),
                    read_box(group.get(), "box", where, path), read_box(group.get(), "bar", where, path)});
  }
  return list;
}

}  // namespace granmix::h5
