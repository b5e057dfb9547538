// Restart checkpoints (see checkpoint.hpp).
#include <io/checkpoint.hpp>

#include <io/h5_util.hpp>
#include <io/layout.hpp>
#include <io/snapshot_h5.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <type_traits>

namespace granmix {

namespace {

constexpr const char* kCheckpointAttribute = "granmix_checkpoint";
constexpr const char* kParticles = "particles";
constexpr const char* kHistory = "pair_history";
constexpr const char* kT0Positions = "t0_positions";

template <class T>
constexpr bool is_real = std::is_floating_point_v<T>;

//! HDF5 file and memory types of a View's element type (double or a 64-bit integer).
template <class T>
hid_t file_type() {
  static_assert(std::is_same_v<T, double> || (std::is_integral_v<T> && sizeof(T) == 8),
                "checkpoint: unsupported field type");
  return is_real<T> ? H5T_IEEE_F64LE : H5T_STD_I64LE;
}
template <class T>
hid_t memory_type() {
  return is_real<T> ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT64;
}

//! The View's extents as dataset dimensions (rank 1 to 3).
template <class V>
std::vector<hsize_t> view_dims(const V& view) {
  std::vector<hsize_t> dims;
  for (unsigned r = 0; r < V::rank; ++r) dims.push_back(view.extent(r));
  return dims;
}

//! Calls f(flat index, element reference) over a View in row-major (C) order of its indices,
//! whatever its layout, so that the file holds (i, j, k) at i*E1*E2 + j*E2 + k.
template <class V, class F>
void for_each_element(const V& view, F&& f) {
  std::size_t at = 0;
  if constexpr (V::rank == 1) {
    for (std::size_t i = 0; i < view.extent(0); ++i) f(at++, view(i));
  } else if constexpr (V::rank == 2) {
    for (std::size_t i = 0; i < view.extent(0); ++i)
      for (std::size_t j = 0; j < view.extent(1); ++j) f(at++, view(i, j));
  } else {
    static_assert(V::rank == 3, "checkpoint: fields of rank 1 to 3");
    for (std::size_t i = 0; i < view.extent(0); ++i)
      for (std::size_t j = 0; j < view.extent(1); ++j)
        for (std::size_t k = 0; k < view.extent(2); ++k) f(at++, view(i, j, k));
  }
}

template <class V>
void write_field(hid_t group, const std::string& name, const V& view, const std::string& path) {
  using T = typename V::non_const_value_type;
  std::vector<T> flat(view.size());
  for_each_element(view, [&flat](std::size_t at, const T& value) { flat[at] = value; });
  h5::write_dataset(group, name, file_type<T>(), memory_type<T>(), view_dims(view), flat.data(), path);
}

template <class V>
void read_field(hid_t group, const std::string& name, V& view, const std::string& path) {
  using T = typename V::non_const_value_type;
  const std::string what = std::string("/") + kParticles + "/" + name;
  h5::Handle dset = h5::open_dataset(group, name, path);
  const std::vector<hsize_t> dims = h5::dataset_dims(dset.get(), path, what), expected = view_dims(view);
  if (dims != expected) {
    std::string shape;
    for (hsize_t d : expected) shape += (shape.empty() ? "" : " x ") + std::to_string(d);
    h5::fail_with(path, "wrong shape of " + what + " in", "expected " + shape);
  }
  const H5T_class_t c = h5::dataset_class(dset.get(), path, what);
  if (c != (is_real<T> ? H5T_FLOAT : H5T_INTEGER))
    h5::fail_with(path, "wrong type of " + what + " in", is_real<T> ? "expected floats" : "expected integers");
  std::vector<T> flat(view.size());
  if (!flat.empty())
    h5::check_status(H5Dread(dset.get(), memory_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, flat.data()), path,
                     "cannot read " + what + " in");
  bool finite = true;
  for_each_element(view, [&](std::size_t at, T& value) {
    value = flat[at];
    if constexpr (is_real<T>) finite = finite && std::isfinite(value);
  });
  if (!finite) h5::fail_with(path, "bad " + what + " in", "non-finite values");
}

template <class T>
std::vector<T> read_vector(hid_t group, const std::string& name, std::size_t columns, const std::string& path,
                           const char* group_name = kHistory) {
  const std::string what = std::string("/") + group_name + "/" + name;
  h5::Handle dset = h5::open_dataset(group, name, path);
  const std::vector<hsize_t> dims = h5::dataset_dims(dset.get(), path, what);
  if (dims.empty() || dims.size() > 2 || (dims.size() == 2) != (columns > 1) || (columns > 1 && dims[1] != columns))
    h5::fail_with(path, "wrong shape of " + what + " in", columns > 1 ? "expected M x 3" : "expected M values");
  if (h5::dataset_class(dset.get(), path, what) != (is_real<T> ? H5T_FLOAT : H5T_INTEGER))
    h5::fail_with(path, "wrong type of " + what + " in", is_real<T> ? "expected floats" : "expected integers");
  std::vector<T> values(dims[0] * columns);
  if (!values.empty())
    h5::check_status(H5Dread(dset.get(), memory_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), path,
                     "cannot read " + what + " in");
  return values;
}

//! fsync of a file or folder; errors are reported (a checkpoint that is not durable is not one).
void sync_path(const std::string& path, bool folder) {
  const int fd = ::open(path.c_str(), folder ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
  if (fd < 0) {
    if (folder) return;  // some file systems do not open folders; the rename is still atomic
    h5::fail_with(path, "cannot sync", std::strerror(errno));
  }
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0 && !folder) h5::fail_with(path, "cannot sync", std::strerror(err));
}

void write_contents(hid_t root, const Checkpoint& c, const std::string& path) {
  h5::write_int_attribute(root, kCheckpointAttribute, kCheckpointLayoutVersion, path);
  c.for_each_attribute([&](const char* name, const auto& member) {
    using T = std::decay_t<decltype(member)>;
    if constexpr (std::is_same_v<T, std::string>)
      h5::write_string_attribute(root, name, member, path);
    else if constexpr (std::is_same_v<T, double>)
      h5::write_double_attribute(root, name, member, path);
    else if constexpr (std::is_same_v<T, bool>)
      h5::write_int_attribute(root, name, member ? 1 : 0, path);
    else
      h5::write_int_attribute(root, name, member, path);
  });
  h5::write_double_attribute(root, "t", c.time(), path);
  h5::write_int_attribute(root, "particles", c.particles.size(), path);
  if (c.row_columns.size() != c.last_row.size())
    h5::fail_with(path, "cannot write", "last row and columns differ in size");
  std::string names;
  for (const std::string& name : c.row_columns) names += (names.empty() ? "" : ",") + name;
  h5::write_string_attribute(root, "last_row_columns", names, path);
  h5::write_dataset(root, "last_row", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {c.last_row.size()}, c.last_row.data(), path);

  {
    h5::Handle group(h5::check(H5Gcreate2(root, kParticles, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), path,
                               "cannot create /particles in"),
                     H5Gclose);
    c.particles.for_each_field(
        [&](const std::string& name, const auto& view) { write_field(group.get(), name, view, path); });
  }
  {
    const PairHistory& h = c.history;
    if (h.partner.size() != h.owner.size() || h.delta.size() != 3 * h.owner.size())
      h5::fail_with(path, "cannot write", "inconsistent pair history sizes");
    h5::Handle group(h5::check(H5Gcreate2(root, kHistory, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), path,
                               "cannot create /pair_history in"),
                     H5Gclose);
    const hsize_t m = h.owner.size();
    h5::write_dataset(group.get(), "owner", H5T_STD_I64LE, H5T_NATIVE_INT64, {m}, h.owner.data(), path);
    h5::write_dataset(group.get(), "partner", H5T_STD_I64LE, H5T_NATIVE_INT64, {m}, h.partner.data(), path);
    h5::write_dataset(group.get(), "delta", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {m, 3}, h.delta.data(), path);
  }
  if (!c.t0_id.empty()) {
    if (c.t0_x.size() != 3 * c.t0_id.size()) h5::fail_with(path, "cannot write", "t0 positions and ids differ in size");
    h5::Handle group(h5::check(H5Gcreate2(root, kT0Positions, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), path,
                               "cannot create /t0_positions in"),
                     H5Gclose);
    const hsize_t n = c.t0_id.size();
    h5::write_dataset(group.get(), "id", H5T_STD_I64LE, H5T_NATIVE_INT64, {n}, c.t0_id.data(), path);
    h5::write_dataset(group.get(), "x", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {n, 3}, c.t0_x.data(), path);
  }
}

h5::Handle open_checkpoint(const std::string& path) {
  h5::Handle file = h5::open_file(path, H5F_ACC_RDONLY);
  if (!h5::attribute_exists(file.get(), kCheckpointAttribute))
    h5::fail_with(path, "cannot restart from", "not a granmix checkpoint (no granmix_checkpoint attribute)");
  const long long version = h5::read_int_attribute(file.get(), kCheckpointAttribute, path, "/");
  if (version != kCheckpointLayoutVersion)
    h5::fail_with(path, "cannot restart from",
                  "checkpoint layout version " + std::to_string(version) + ", this granmix reads version " +
                      std::to_string(kCheckpointLayoutVersion));
  return file;
}

}  // namespace

std::string checkpoint_path(const std::string& output) {
  const std::filesystem::path p(output);
  const std::string stem = p.has_extension() ? p.stem().string() : p.filename().string();
  return (p.parent_path() / (stem + ".checkpoint.h5")).string();
}

void write_checkpoint(const std::string& path, const Checkpoint& c) {
  h5::QuietErrors quiet;
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  try {
    {
      h5::Handle fapl = h5::file_access_list(tmp);
      h5::Handle file(
          h5::check(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), tmp, "cannot create checkpoint"),
          H5Fclose);
      write_contents(file.get(), c, tmp);
      h5::check_status(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), tmp, "cannot flush");
      if (file.reset() < 0) h5::fail(tmp, "cannot close");
    }
    sync_path(tmp, false);
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      h5::fail_with(path, "cannot move the new checkpoint " + tmp + " to", std::strerror(errno));
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  sync_path(folder.empty() ? std::string(".") : folder.string(), true);
}

bool is_checkpoint_file(const std::string& path) {
  try {
    h5::QuietErrors quiet;
    const h5::Handle file = h5::open_file(path, H5F_ACC_RDONLY);
    return h5::attribute_exists(file.get(), kCheckpointAttribute);
  } catch (const IoError&) {
    return false;
  }
}

CheckpointHeader read_checkpoint_header(const std::string& path) {
  h5::QuietErrors quiet;
  h5::Handle file = open_checkpoint(path);
  CheckpointHeader h;
  h.scene = h5::read_string_attribute(file.get(), "scene", path, "/");
  h.output = h5::read_string_attribute(file.get(), "output", path, "/");
  h.step = h5::read_int_attribute(file.get(), "step", path, "/");
  h.dt = h5::read_double_attribute(file.get(), "dt", path, "/");
  return h;
}

Checkpoint read_checkpoint(const std::string& path) {
  h5::QuietErrors quiet;
  h5::Handle file = open_checkpoint(path);
  const hid_t root = file.get();
  Checkpoint c;
  auto text = [&](const char* name) { return h5::read_string_attribute(root, name, path, "/"); };
  auto integer = [&](const char* name) {
    return static_cast<std::int64_t>(h5::read_int_attribute(root, name, path, "/"));
  };
  auto bad = [&path](const std::string& why) { h5::fail_with(path, "bad checkpoint", why); };
  c.for_each_attribute([&](const char* name, auto& member) {
    using T = std::decay_t<decltype(member)>;
    if constexpr (std::is_same_v<T, std::string>)
      member = text(name);
    else if constexpr (std::is_same_v<T, double>)
      member = h5::read_double_attribute(root, name, path, "/");
    else if constexpr (std::is_same_v<T, bool>)
      member = integer(name) != 0;
    else
      member = static_cast<T>(integer(name));
  });
  const std::int64_t n = integer("particles");
  {
    const std::string names = text("last_row_columns");
    std::size_t start = 0;
    while (start <= names.size() && !names.empty()) {
      const std::size_t comma = std::min(names.find(',', start), names.size());
      c.row_columns.push_back(names.substr(start, comma - start));
      start = comma + 1;
    }
    h5::Handle dset = h5::open_dataset(root, "last_row", path);
    const std::vector<hsize_t> dims = h5::dataset_dims(dset.get(), path, "/last_row");
    if (dims.size() != 1 || dims[0] != c.row_columns.size() ||
        h5::dataset_class(dset.get(), path, "/last_row") != H5T_FLOAT)
      bad("/last_row does not match last_row_columns");
    c.last_row.resize(dims[0]);
    if (!c.last_row.empty())
      h5::check_status(H5Dread(dset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, c.last_row.data()), path,
                       "cannot read /last_row in");
    if (c.last_row.empty()) bad("no last row");
  }

  if (c.step < 0) bad("step < 0");
  {
    const BarDrive& d = c.bar_drive;
    if (!std::isfinite(d.offset) || !std::isfinite(d.velocity) || !std::isfinite(d.shift) ||
        !std::isfinite(d.force_x) || d.stalled_steps < 0 || d.stalled_steps > c.step)
      bad("bad bar drive state (bar_offset, bar_velocity, bar_shift, bar_force_x finite; bar_stalled_steps in [0, "
          "step])");
  }
  if (!(c.dt > 0) || !std::isfinite(c.dt)) bad("dt must be finite and > 0");
  if (c.next_row < 1 || c.next_snapshot < 1) bad("next_row and next_snapshot must be >= 1");
  if (c.last_snapshot_step < 0 || c.last_snapshot_step > c.step) bad("last_snapshot_step outside [0, step]");
  if (c.steps_per_row < 1 || c.steps_per_snapshot < c.steps_per_row)
    bad("bad schedule (steps_per_row, steps_per_snapshot)");
  if (!(c.extent.rmin > 0) || !(c.extent.rmax >= c.extent.rmin) || !std::isfinite(c.extent.rmax) ||
      !std::isfinite(c.extent.height) || !std::isfinite(c.extent.vmax))
    bad("bad bed extent");
  if (n < 1 || n > 1'000'000'000) bad("particles must be in [1, 1e9]");
  if (c.output.empty()) bad("empty output name");

  {
    h5::Handle group = h5::open_group(root, kParticles, path);
    c.particles = HostParticles(static_cast<int>(n));
    c.particles.for_each_field([&](const std::string& name, auto& view) { read_field(group.get(), name, view, path); });
  }
  for (int i = 0; i < c.particles.size(); ++i)
    if (!(c.particles.radius(i) > 0) || !(c.particles.mass(i) > 0) || !(c.particles.inertia(i) > 0))
      bad("particle row " + std::to_string(i) + ": radius, mass and inertia must be > 0");
  {
    h5::Handle group = h5::open_group(root, kHistory, path);
    c.history.owner = read_vector<GlobalId>(group.get(), "owner", 1, path);
    c.history.partner = read_vector<GlobalId>(group.get(), "partner", 1, path);
    c.history.delta = read_vector<double>(group.get(), "delta", 3, path);
    if (c.history.partner.size() != c.history.owner.size() || c.history.delta.size() != 3 * c.history.owner.size())
      bad("/pair_history: owner, partner and delta differ in length");
    for (double d : c.history.delta)
      if (!std::isfinite(d)) bad("/pair_history/delta: non-finite values");
  }
  if (h5::link_exists(root, kT0Positions)) {
    h5::Handle group = h5::open_group(root, kT0Positions, path);
    c.t0_id = read_vector<std::int64_t>(group.get(), "id", 1, path, kT0Positions);
    c.t0_x = read_vector<double>(group.get(), "x", 3, path, kT0Positions);
    if (c.t0_x.size() != 3 * c.t0_id.size()) bad("/t0_positions: id and x differ in length");
    for (std::size_t k = 1; k < c.t0_id.size(); ++k)
      if (!(c.t0_id[k] > c.t0_id[k - 1])) bad("/t0_positions/id: ids must increase");
    for (double x : c.t0_x)
      if (!std::isfinite(x)) bad("/t0_positions/x: non-finite values");
  }
  return c;
}

}  // namespace granmix
