//! OutputFile::append: continue an existing granmix file (restart).
#include "io_test_support.hpp"

#include <io/reader.hpp>

#include <gtest/gtest.h>

#include <hdf5.h>

#include <cmath>

namespace granmix::iotest {
namespace {

TEST(Append, ContinuesNumberingRowsAndColumnOrder) {
  ScratchDir dir;
  const std::string path = dir.file("run.h5");
  write_synthetic_file(path, 2, 8, 7);
  {
    OutputFile out = OutputFile::append(path);
    EXPECT_EQ(out.snapshot_count(), 2u);
    EXPECT_EQ(out.row_count(), 7u);
    EXPECT_EQ(out.columns(), kColumns);  // declared order, not alphabetical
    for (int i = 7; i < 10; ++i) out.append_row(synthetic_row(i));
    out.write_snapshot(synthetic_time(2), synthetic_store(8, 2));
    out.add_column("Pi");
    out.append_row({0, 0, 0, 0, 0, 42.0});
  }
  EXPECT_EQ(count_snapshots(path), 3u);
  EXPECT_EQ(read_snapshot(path, 2).t, synthetic_time(2));
  const std::vector<double> t = read_timeseries(path, "t");
  ASSERT_EQ(t.size(), 11u);
  EXPECT_EQ(t[9], synthetic_row(9)[0]);
  const std::vector<double> pi = read_timeseries(path, "Pi");
  ASSERT_EQ(pi.size(), 11u);
  EXPECT_TRUE(std::isnan(pi[9]));
  EXPECT_EQ(pi[10], 42.0);
  EXPECT_EQ(read_root_string_attribute(path, "scene"), test_attributes().scene);
  const std::string xdmf = read_file(dir.file("run.xdmf"));
  EXPECT_NE(xdmf.find("/snapshots/000002/x"), std::string::npos) << xdmf;
  EXPECT_EQ(timeseries_columns(path).back(), "Pi");
}

TEST(Append, ContinuesAfterTheLastIndexWhenOneIsMissing) {
  ScratchDir dir;
  const std::string path = dir.file("run.h5");
  write_synthetic_file(path, 3, 4, 0);
  {
    hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    ASSERT_GE(H5Ldelete(f, "/snapshots/000001", H5P_DEFAULT), 0);
    H5Fclose(f);
  }
  OutputFile out = OutputFile::append(path);
  EXPECT_EQ(out.snapshot_count(), 2u);
  out.write_snapshot(9.0, synthetic_store(4, 0));
  out.close();
  EXPECT_EQ(read_snapshot(path, 3).t, 9.0);
  EXPECT_EQ(read_last_snapshot(path).t, 9.0);
}

TEST(Append, RejectsFilesThatAreNotGranmixOutput) {
  ScratchDir dir;
  const std::string path = dir.file("plain.h5");
  H5Fclose(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  testing::internal::CaptureStderr();
  try {
    OutputFile::append(path);
    ADD_FAILURE() << "append accepted a plain HDF5 file";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("not a granmix output file"), std::string::npos) << e.what();
    EXPECT_EQ(e.path(), path);
  }
  EXPECT_THROW(OutputFile::append(dir.file("missing.h5")), IoError);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

}  // namespace
}  // namespace granmix::iotest
