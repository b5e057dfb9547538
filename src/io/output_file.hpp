#pragma once
//! Incremental HDF5 output of a run: root attributes, /timeseries columns appended one row at
//! a time (buffered, written in blocks) and /snapshots/NNNNNN particle snapshots, plus an XDMF
//! sidecar for ParaView. The file on disk is consistent after every public call that writes
//! (each ends with H5Fflush), so a reader can open it during the run and a killed process
//! leaves it readable up to the last completed call. Rows still buffered in memory are lost
//! then; flush() bounds that loss. Not thread-safe (serial HDF5).
#include <io/io_error.hpp>
#include <io/snapshot.hpp>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace granmix {

//! Root attributes describing the run.
struct RunAttributes {
  std::string scene;    //!< the resolved scene, as TOML text
  std::string version;  //!< stored as granmix_version
  std::string backend;
  int threads = 1;
  double dt = 0;
};

struct OutputOptions {
  //! Timeseries rows kept in memory before they are written out (and the file flushed).
  std::size_t rows_per_block = 1024;
  //! Rewrite `<stem>.xdmf` after every snapshot.
  bool write_xdmf = true;
};

class OutputFile {
 public:
  using Attributes = RunAttributes;
  using Options = OutputOptions;

  //! Creates (truncates) path with the given attributes and timeseries columns.
  //! Throws IoError if the file cannot be created, std::invalid_argument for bad column names.
  static OutputFile create(const std::string& path, const Attributes& attributes,
                           const std::vector<std::string>& timeseries_columns, const Options& options = {});
  //! Opens an existing granmix file to continue it: columns, row count and snapshot numbering
  //! come from the file. Throws IoError if it is missing or not a granmix output file.
  static OutputFile append(const std::string& path, const Options& options = {});

  OutputFile(OutputFile&&) noexcept;
  OutputFile& operator=(OutputFile&&) noexcept;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  //! Closes the file; errors are reported as a one-line warning on stderr (call close() to get them).
  ~OutputFile();

  const std::string& path() const;
  const std::vector<std::string>& columns() const;
  //! Rows so far, written and buffered.
  std::size_t row_count() const;
  //! Number of snapshots in the file. The next one gets the index after the highest present
  //! (equal to snapshot_count() unless a group was deleted by hand).
  std::size_t snapshot_count() const;

  //! One value per column, in the order of columns(). std::invalid_argument on a size mismatch.
  void append_row(const std::vector<double>& row);
  //! Declares a further column; its earlier rows read as NaN. Later rows carry a value for it.
  void add_column(const std::string& name);

  //! Writes the buffered rows and the snapshot (rows sorted by id), flushes, rewrites the XDMF.
  void write_snapshot(double t, const HostParticles& store);
  //! The same for a prepared snapshot, written in its row order (make_snapshot sorts by id).
  //! std::invalid_argument if its field sizes disagree.
  void write_snapshot(const Snapshot& snapshot);

  //! Writes the buffered rows and flushes the file to disk.
  void flush();
  //! Flushes and closes; afterwards only destruction is allowed. Throws IoError.
  //! After any IoError from a write, destroy the object: the file keeps its last flushed state.
  void close();

 private:
  struct Impl;
  explicit OutputFile(std::unique_ptr<Impl> impl);
  Impl& impl() const;
  std::unique_ptr<Impl> impl_;
};

namespace output_layout {
//! The root attributes of an output file (scene, granmix_version, backend, threads, dt,
//! layout_version) into the open file root; shared by the output and its results copy.
void write_root_attributes(long long root, const RunAttributes& attributes, const std::string& path);
//! A new /timeseries group that keeps its columns in creation order; its hid_t (close it with H5Gclose).
long long create_timeseries_group(long long root, const std::string& path);
}  // namespace output_layout

}  // namespace granmix
