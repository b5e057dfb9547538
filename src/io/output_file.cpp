#include <io/output_file.hpp>

#include <io/h5_util.hpp>
#include <io/layout.hpp>
#include <io/snapshot_h5.hpp>
#include <io/xdmf.hpp>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace granmix {

namespace {

constexpr hsize_t kChunkRows = 1024;  // 8 KiB chunks: small files stay small, long runs stay fast

void check_column_name(const std::string& name, const std::vector<std::string>& existing) {
  if (name.empty() || name == "." || name.find('/') != std::string::npos) {
    throw std::invalid_argument("granmix io: invalid timeseries column name '" + name + "'");
  }
  if (std::find(existing.begin(), existing.end(), name) != existing.end()) {
    throw std::invalid_argument("granmix io: duplicate timeseries column '" + name + "'");
  }
}

//! 1-D float64 column of the given length, chunked and unlimited; unwritten rows read as NaN.
h5::Handle create_column(hid_t group, const std::string& name, hsize_t length, const std::string& path) {
  const std::string action = "cannot create timeseries column " + name + " in";
  const hsize_t max = H5S_UNLIMITED;
  h5::Handle space(h5::check(H5Screate_simple(1, &length, &max), path, action), H5Sclose);
  h5::Handle dcpl(h5::check(H5Pcreate(H5P_DATASET_CREATE), path, action), H5Pclose);
  h5::check_status(H5Pset_chunk(dcpl.get(), 1, &kChunkRows), path, action);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  h5::check_status(H5Pset_fill_value(dcpl.get(), H5T_NATIVE_DOUBLE, &nan), path, action);
  return h5::Handle(
      h5::check(H5Dcreate2(group, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                path, action),
      H5Dclose);
}

}  // namespace

struct OutputFile::Impl {
  std::string path;
  Options options;
  h5::Handle file, timeseries, snapshots;
  std::vector<std::string> columns;
  std::vector<h5::Handle> column_sets;
  hsize_t rows_written = 0;
  std::vector<double> pending;  //!< buffered rows, row-major, columns.size() values each
  std::vector<XdmfSnapshot> snapshot_list;

  std::size_t pending_rows() const { return columns.empty() ? 0 : pending.size() / columns.size(); }
  std::size_t next_index() const { return snapshot_list.empty() ? 0 : snapshot_list.back().index + 1; }

  void write_pending() {
    const hsize_t n = pending_rows();
    if (n == 0) return;
    const hsize_t length = rows_written + n;
    std::vector<double> column(n);
    h5::Handle memory(h5::check(H5Screate_simple(1, &n, nullptr), path, "cannot write timeseries to"), H5Sclose);
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const std::string action = "cannot write timeseries column " + columns[c] + " to";
      for (hsize_t i = 0; i < n; ++i) column[i] = pending[i * columns.size() + c];
      const hid_t dset = column_sets[c].get();
      h5::check_status(H5Dset_extent(dset, &length), path, action);
      h5::Handle space(h5::check(H5Dget_space(dset), path, action), H5Sclose);
      h5::check_status(H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, &rows_written, nullptr, &n, nullptr), path,
                       action);
      h5::check_status(H5Dwrite(dset, H5T_NATIVE_DOUBLE, memory.get(), space.get(), H5P_DEFAULT, column.data()), path,
                       action);
    }
    rows_written = length;
    pending.clear();
  }

  //! Rows first, then H5Fflush: a reader of the flushed file sees all columns of equal length.
  void flush() {
    write_pending();
    h5::check_status(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), path, "cannot flush");
  }

  void write_sidecar() const {
    if (options.write_xdmf) write_xdmf(path, snapshot_list);
  }

  void open_columns() {
    for (const std::string& name : h5::link_names(timeseries.get(), path)) {
      h5::Handle dset = h5::open_dataset(timeseries.get(), name, path);
      const std::string what = std::string("/") + layout::kTimeseries + "/" + name;
      if (h5::dataset_dims(dset.get(), path, what).size() != 1 ||
          h5::dataset_class(dset.get(), path, what) != H5T_FLOAT) {
        h5::fail_with(path, "cannot continue", what + " is not a 1-D float column");
      }
      columns.push_back(name);
      column_sets.push_back(std::move(dset));
    }
    std::vector<hsize_t> lengths;
    for (std::size_t c = 0; c < columns.size(); ++c) {
      lengths.push_back(h5::dataset_dims(column_sets[c].get(), path, columns[c])[0]);
    }
    rows_written = lengths.empty() ? 0 : *std::min_element(lengths.begin(), lengths.end());
    // Columns differ in length only if a process died inside a flush: drop the partial row block.
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (lengths[c] != rows_written) {
        h5::check_status(H5Dset_extent(column_sets[c].get(), &rows_written), path,
                         "cannot repair column " + columns[c] + " in");
      }
    }
  }

  void close() {
    if (!file.valid()) return;
    flush();
    column_sets.clear();
    timeseries.reset();
    snapshots.reset();
    if (file.reset() < 0) h5::fail(path, "cannot close");
  }
};

OutputFile::OutputFile(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
OutputFile::OutputFile(OutputFile&&) noexcept = default;
OutputFile& OutputFile::operator=(OutputFile&& other) noexcept {
  if (this != &other) {
    OutputFile old(std::move(*this));  // closes our current file (if any) at the end of scope
    impl_ = std::move(other.impl_);
  }
  return *this;
}

OutputFile::~OutputFile() {
  if (!impl_) return;
  h5::QuietErrors quiet;
  auto impl = std::move(impl_);  // its handles close inside the quiet scope, even on failure
  try {
    impl->close();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "granmix: warning: %s\n", e.what());
  }
}

OutputFile::Impl& OutputFile::impl() const {
  if (!impl_) throw std::logic_error("granmix io: use of a closed or moved-from OutputFile");
  return *impl_;
}

OutputFile OutputFile::create(const std::string& path, const Attributes& attributes,
                              const std::vector<std::string>& timeseries_columns, const Options& options) {
  std::vector<std::string> seen;
  for (const std::string& name : timeseries_columns) {
    check_column_name(name, seen);
    seen.push_back(name);
  }
  h5::QuietErrors quiet;
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  impl->options = options;
  {
    h5::Handle fapl = h5::file_access_list(path);
    impl->file = h5::Handle(
        h5::check(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), path, "cannot create output file"),
        H5Fclose);
  }
  const hid_t root = impl->file.get();
  output_layout::write_root_attributes(root, attributes, path);

  { impl->timeseries = h5::Handle(output_layout::create_timeseries_group(root, path), H5Gclose); }
  impl->snapshots = h5::Handle(h5::check(H5Gcreate2(root, layout::kSnapshots, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                                         path, "cannot create /snapshots in"),
                               H5Gclose);
  for (const std::string& name : timeseries_columns) {
    impl->column_sets.push_back(create_column(impl->timeseries.get(), name, 0, path));
    impl->columns.push_back(name);
  }
  impl->flush();
  impl->write_sidecar();  // replaces a stale sidecar of an earlier run with the same name
  return OutputFile(std::move(impl));
}

OutputFile OutputFile::append(const std::string& path, const Options& options) {
  h5::QuietErrors quiet;
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  impl->options = options;
  impl->file = h5::open_file(path, H5F_ACC_RDWR);
  const hid_t root = impl->file.get();
  if (!h5::attribute_exists(root, layout::kVersionAttribute)) {
    h5::fail_with(path, "cannot continue", "not a granmix output file (no granmix_version attribute)");
  }
  impl->timeseries = h5::open_group(root, layout::kTimeseries, path);
  impl->snapshots = h5::open_group(root, layout::kSnapshots, path);
  impl->open_columns();
  impl->snapshot_list = h5::list_snapshots(impl->snapshots.get(), path);
  impl->flush();
  impl->write_sidecar();
  return OutputFile(std::move(impl));
}

const std::string& OutputFile::path() const { return impl().path; }
const std::vector<std::string>& OutputFile::columns() const { return impl().columns; }
std::size_t OutputFile::row_count() const { return impl().rows_written + impl().pending_rows(); }
std::size_t OutputFile::snapshot_count() const { return impl().snapshot_list.size(); }

void OutputFile::append_row(const std::vector<double>& row) {
  Impl& self = impl();
  if (row.size() != self.columns.size()) {
    throw std::invalid_argument("granmix io: timeseries row has " + std::to_string(row.size()) + " values, file '" +
                                self.path + "' has " + std::to_string(self.columns.size()) + " columns");
  }
  self.pending.insert(self.pending.end(), row.begin(), row.end());
  if (self.pending_rows() >= std::max<std::size_t>(self.options.rows_per_block, 1)) {
    h5::QuietErrors quiet;
    self.flush();
  }
}

void OutputFile::add_column(const std::string& name) {
  Impl& self = impl();
  check_column_name(name, self.columns);
  h5::QuietErrors quiet;
  // Buffered rows have no value for the new column: write them first, so it starts at the
  // current length and its fill value (NaN) stands for the earlier rows.
  self.write_pending();
  self.column_sets.push_back(create_column(self.timeseries.get(), name, self.rows_written, self.path));
  self.columns.push_back(name);
  self.flush();
}

void OutputFile::write_snapshot(double t, const HostParticles& store) { write_snapshot(make_snapshot(t, store)); }

void OutputFile::write_snapshot(const Snapshot& snap) {
  Impl& self = impl();
  const std::size_t n = snap.size();
  if (snap.x.size() != 3 * n || snap.v.size() != 3 * n || snap.w.size() != 3 * n || snap.r.size() != n) {
    throw std::invalid_argument("granmix io: inconsistent snapshot field sizes for '" + self.path + "'");
  }
  h5::QuietErrors quiet;
  const std::size_t index = self.next_index();
  h5::write_snapshot_group(self.snapshots.get(), index, snap, self.path);
  self.flush();
  self.snapshot_list.push_back({index, snap.t, n, snap.box, snap.bar});
  self.write_sidecar();
}

void OutputFile::flush() {
  h5::QuietErrors quiet;
  impl().flush();
}

void OutputFile::close() {
  if (!impl_) return;
  h5::QuietErrors quiet;
  auto impl = std::move(impl_);
  impl->close();
}

namespace output_layout {

void write_root_attributes(long long root_id, const RunAttributes& attributes, const std::string& path) {
  const hid_t root = static_cast<hid_t>(root_id);
  h5::write_string_attribute(root, "scene", attributes.scene, path);
  h5::write_string_attribute(root, layout::kVersionAttribute, attributes.version, path);
  h5::write_string_attribute(root, "backend", attributes.backend, path);
  h5::write_int_attribute(root, "threads", attributes.threads, path);
  h5::write_double_attribute(root, "dt", attributes.dt, path);
  h5::write_int_attribute(root, layout::kLayoutVersionAttribute, layout::kLayoutVersion, path);
}

long long create_timeseries_group(long long root, const std::string& path) {
  // Tracking creation order keeps the declared column order (HDF5 lists by name otherwise).
  h5::Handle gcpl(h5::check(H5Pcreate(H5P_GROUP_CREATE), path, "cannot create /timeseries in"), H5Pclose);
  h5::check_status(H5Pset_link_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED), path,
                   "cannot create /timeseries in");
  return h5::check(H5Gcreate2(static_cast<hid_t>(root), layout::kTimeseries, H5P_DEFAULT, gcpl.get(), H5P_DEFAULT),
                   path, "cannot create /timeseries in");
}

}  // namespace output_layout

}  // namespace granmix
