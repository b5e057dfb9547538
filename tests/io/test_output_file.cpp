//! OutputFile written, then read back with granmix's own reader.
#include "io_test_support.hpp"

#include <io/reader.hpp>

#include <gtest/gtest.h>

#include <hdf5.h>

#include <cmath>
#include <type_traits>

namespace granmix::iotest {
namespace {

void expect_snapshot_equal(const Snapshot& a, const Snapshot& b) {
  EXPECT_EQ(a.t, b.t);
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.v, b.v);
  EXPECT_EQ(a.w, b.w);
  EXPECT_EQ(a.r, b.r);
}

TEST(OutputFile, RoundTripWithOwnReader) {
  ScratchDir dir;
  const std::string path = dir.file("run.h5");
  OutputOptions options;
  options.rows_per_block = 1000;  // 2500 rows: two full blocks and a remainder at close
  write_synthetic_file(path, 3, 25, 2500, options);

  const RunAttributes a = read_run_attributes(path);
  const RunAttributes e = test_attributes();
  EXPECT_EQ(a.scene, e.scene);
  EXPECT_EQ(a.version, e.version);
  EXPECT_EQ(a.backend, e.backend);
  EXPECT_EQ(a.threads, e.threads);
  EXPECT_EQ(a.dt, e.dt);
  EXPECT_EQ(read_root_string_attribute(path, "backend"), "serial");

  EXPECT_EQ(timeseries_columns(path), kColumns);
  for (std::size_t c = 0; c < kColumns.size(); ++c) {
    const std::vector<double> values = read_timeseries(path, kColumns[c]);
    ASSERT_EQ(values.size(), 2500u) << kColumns[c];
    for (int i = 0; i < 2500; ++i)
      ASSERT_EQ(values[static_cast<std::size_t>(i)], synthetic_row(i)[c]) << kColumns[c] << " row " << i;
  }

  ASSERT_EQ(count_snapshots(path), 3u);
  for (int s = 0; s < 3; ++s) {
    expect_snapshot_equal(read_snapshot(path, static_cast<std::size_t>(s)),
                          make_snapshot(synthetic_time(s), synthetic_store(25, s)));
  }
  expect_snapshot_equal(read_last_snapshot(path), make_snapshot(synthetic_time(2), synthetic_store(25, 2)));
  EXPECT_EQ(H5Fget_obj_count(static_cast<hid_t>(H5F_OBJ_ALL), H5F_OBJ_ALL), 0) << "leaked HDF5 identifiers";
}

TEST(OutputFile, CountsRowsAndSnapshots) {
  ScratchDir dir;
  OutputFile out = OutputFile::create(dir.file("a.h5"), test_attributes(), kColumns);
  EXPECT_EQ(out.snapshot_count(), 0u);
  out.append_row(synthetic_row(0));
  out.append_row(synthetic_row(1));
  EXPECT_EQ(out.row_count(), 2u);
  out.write_snapshot(0.0, synthetic_store(4, 0));
  out.write_snapshot(0.5, synthetic_store(4, 1));
  EXPECT_EQ(out.snapshot_count(), 2u);
  EXPECT_EQ(out.columns(), kColumns);
  EXPECT_EQ(out.path(), dir.file("a.h5"));
}

TEST(OutputFile, RejectsBadRowsAndColumns) {
  ScratchDir dir;
  EXPECT_THROW(OutputFile::create(dir.file("a.h5"), test_attributes(), {"t", "t"}), std::invalid_argument);
  EXPECT_THROW(OutputFile::create(dir.file("b.h5"), test_attributes(), {"a/b"}), std::invalid_argument);
  OutputFile out = OutputFile::create(dir.file("c.h5"), test_attributes(), kColumns);
  EXPECT_THROW(out.append_row({1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(out.add_column("kinetic_energy"), std::invalid_argument);
  Snapshot bad;
  bad.id = {1, 2};
  EXPECT_THROW(out.write_snapshot(bad), std::invalid_argument);
  EXPECT_EQ(out.row_count(), 0u);
}

TEST(OutputFile, AddColumnBackfillsNaN) {
  ScratchDir dir;
  const std::string path = dir.file("a.h5");
  {
    OutputOptions options;
    options.rows_per_block = 2;  // one row still buffered when the column is added
    OutputFile out = OutputFile::create(path, test_attributes(), {"t", "kinetic_energy"}, options);
    for (int i = 0; i < 3; ++i) out.append_row({0.1 * i, 1.0 * i});
    out.add_column("Pi");
    EXPECT_THROW(out.append_row({1.0, 2.0}), std::invalid_argument);
    out.append_row({0.3, 3.0, 30.0});
    out.append_row({0.4, 4.0, 40.0});
    EXPECT_EQ(out.row_count(), 5u);
  }
  EXPECT_EQ(timeseries_columns(path), (std::vector<std::string>{"t", "kinetic_energy", "Pi"}));
  const std::vector<double> pi = read_timeseries(path, "Pi");
  ASSERT_EQ(pi.size(), 5u);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::isnan(pi[static_cast<std::size_t>(i)])) << i;
  EXPECT_EQ(pi[3], 30.0);
  EXPECT_EQ(pi[4], 40.0);
  EXPECT_EQ(read_timeseries(path, "kinetic_energy"), (std::vector<double>{0, 1, 2, 3, 4}));
}

TEST(OutputFile, LongSceneAttribute) {
  // Larger than the 64 KiB an attribute may take in an object header.
  ScratchDir dir;
  const std::string path = dir.file("a.h5");
  RunAttributes a = test_attributes();
  for (int i = 0; a.scene.size() < 300000; ++i) a.scene += "key_" + std::to_string(i) + " = \"välue\"\n";
  OutputFile::create(path, a, kColumns).close();
  EXPECT_EQ(read_root_string_attribute(path, "scene"), a.scene);
}

TEST(OutputFile, EmptySnapshot) {
  ScratchDir dir;
  const std::string path = dir.file("a.h5");
  OutputFile::create(path, test_attributes(), kColumns).write_snapshot(1.0, HostParticles(0));
  const Snapshot snap = read_last_snapshot(path);
  EXPECT_EQ(snap.t, 1.0);
  EXPECT_EQ(snap.size(), 0u);
}

TEST(OutputFile, CreateTruncatesAnExistingFile) {
  ScratchDir dir;
  const std::string path = dir.file("a.h5");
  write_synthetic_file(path, 2, 5, 4);
  ASSERT_EQ(count_snapshots(path), 2u);
  OutputFile::create(path, test_attributes(), kColumns).close();
  EXPECT_EQ(count_snapshots(path), 0u);
  EXPECT_TRUE(read_timeseries(path, "t").empty());
}

TEST(OutputFile, MovableNotCopyable) {
  static_assert(!std::is_copy_constructible_v<OutputFile>);
  static_assert(!std::is_copy_assignable_v<OutputFile>);
  ScratchDir dir;
  OutputFile a = OutputFile::create(dir.file("a.h5"), test_attributes(), kColumns);
  a.append_row(synthetic_row(0));
  OutputFile b(std::move(a));
  EXPECT_THROW(a.append_row(synthetic_row(1)), std::logic_error);  // NOLINT(bugprone-use-after-move)
  b.append_row(synthetic_row(1));
  b = OutputFile::create(dir.file("b.h5"), test_attributes(), kColumns);  // closes a.h5
  EXPECT_EQ(read_timeseries(dir.file("a.h5"), "t").size(), 2u);
  b.close();
  EXPECT_THROW(b.flush(), std::logic_error);
}

}  // namespace
}  // namespace granmix::iotest
