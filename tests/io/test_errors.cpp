//! Failures surface as IoError naming the file and the reason, with nothing printed by HDF5.
#include "io_test_support.hpp"

#include <io/reader.hpp>

#include <gtest/gtest.h>

#include <hdf5.h>

#include <csignal>
#include <functional>

#include <sys/resource.h>
#include <sys/stat.h>

namespace granmix::iotest {
namespace {

//! Runs f, expects an IoError whose message contains path and every fragment, and expects
//! stderr to stay empty (no HDF5 error-stack dump) and, unless a file is meant to stay open,
//! no HDF5 identifier left open.
void expect_io_error(const std::function<void()>& f, const std::string& path, const std::vector<std::string>& fragments,
                     bool check_leaks = true) {
  testing::internal::CaptureStderr();
  std::string message;
  bool thrown = false;
  try {
    f();
  } catch (const IoError& e) {
    thrown = true;
    message = e.what();
    EXPECT_EQ(e.path(), path);
  }
  const std::string err = testing::internal::GetCapturedStderr();
  ASSERT_TRUE(thrown) << "no IoError for " << path;
  EXPECT_NE(message.find(path), std::string::npos) << message;
  for (const std::string& fragment : fragments) EXPECT_NE(message.find(fragment), std::string::npos) << message;
  EXPECT_EQ(err, "") << "stderr should stay quiet";
  if (check_leaks) {
    EXPECT_EQ(H5Fget_obj_count(static_cast<hid_t>(H5F_OBJ_ALL), H5F_OBJ_ALL), 0)
        << "identifiers leaked on the error path";
  }
}

TEST(Errors, UnwritablePath) {
  ScratchDir dir;
  const std::string no_dir = dir.file("no-such-dir/out.h5");
  expect_io_error([&] { OutputFile::create(no_dir, test_attributes(), kColumns); }, no_dir,
                  {"cannot create output file", "No such file or directory"});
  write_file(dir.file("plain"), "x");
  const std::string under_file = dir.file("plain/out.h5");
  expect_io_error([&] { OutputFile::create(under_file, test_attributes(), kColumns); }, under_file,
                  {"Not a directory"});
}

TEST(Errors, UnwritableSidecar) {
  ScratchDir dir;
  ASSERT_EQ(::mkdir(dir.file("run.xdmf.tmp").c_str(), 0755), 0);  // the sidecar's temporary cannot be created
  expect_io_error([&] { OutputFile::create(dir.file("run.h5"), test_attributes(), kColumns); }, dir.file("run.xdmf"),
                  {"XDMF", "Is a directory"});
}

TEST(Errors, DiskFull) {
  // A file-size limit makes write() fail with EFBIG as a full disk fails with ENOSPC.
  ScratchDir dir;
  const std::string path = dir.file("full.h5");
  OutputFile out = OutputFile::create(path, test_attributes(), kColumns);
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  auto saved_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit limited = saved;
  limited.rlim_cur = 64 * 1024;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &limited), 0);
  const auto store = synthetic_store(20000, 0);  // about 1.8 MB
  expect_io_error([&] { out.write_snapshot(0.0, store); }, path, {"File too large"}, false);
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, saved_handler);
  testing::internal::CaptureStderr();
  { OutputFile gone = std::move(out); }  // closing the damaged file may warn, in one line
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(err.find("HDF5-DIAG"), std::string::npos) << err;
  EXPECT_EQ(H5Fget_obj_count(static_cast<hid_t>(H5F_OBJ_ALL), H5F_OBJ_ALL), 0);
}

TEST(Errors, MissingAndNonHdf5Files) {
  ScratchDir dir;
  const std::string missing = dir.file("missing.h5");
  expect_io_error([&] { read_last_snapshot(missing); }, missing, {"No such file or directory"});
  expect_io_error([&] { read_timeseries(missing, "t"); }, missing, {"No such file or directory"});
  const std::string text = dir.file("text.h5");
  write_file(text, "this is not HDF5\n");
  expect_io_error([&] { count_snapshots(text); }, text, {"not an HDF5 file"});
  expect_io_error([&] { read_root_string_attribute(text, "scene"); }, text, {"not an HDF5 file"});
  expect_io_error([&] { read_last_snapshot(dir.path()); }, dir.path(), {"not a regular file"});
}

TEST(Errors, TruncatedFile) {
  ScratchDir dir;
  const std::string good = dir.file("good.h5");
  write_synthetic_file(good, 3, 200, 50);
  const std::string bytes = read_file(good);
  ASSERT_GT(bytes.size(), 10000u);
  const std::string cut = dir.file("cut.h5");
  write_file(cut, bytes.substr(0, bytes.size() / 2));
  expect_io_error([&] { read_last_snapshot(cut); }, cut, {"truncated"});
  expect_io_error([&] { count_snapshots(cut); }, cut, {"truncated"});
  expect_io_error([&] { read_timeseries(cut, "t"); }, cut, {"truncated"});
  expect_io_error([&] { read_run_attributes(cut); }, cut, {"truncated"});
  expect_io_error([&] { OutputFile::append(cut); }, cut, {"truncated"});
}

//! Edits a valid file with the raw HDF5 API to break its layout.
void edit(const std::string& path, const std::function<void(hid_t)>& f) {
  hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  f(file);
  H5Fclose(file);
}

TEST(Errors, MissingGroupsDatasetsAndWrongShapes) {
  ScratchDir dir;
  const std::string path = dir.file("run.h5");
  write_synthetic_file(path, 3, 6, 4);
  edit(path, [](hid_t f) {
    H5Ldelete(f, "/snapshots/000000/r", H5P_DEFAULT);
    H5Ldelete(f, "/snapshots/000001/x", H5P_DEFAULT);
    const hsize_t dims[2] = {6, 2};
    hid_t space = H5Screate_simple(2, dims, nullptr);
    hid_t d = H5Dcreate2(f, "/snapshots/000001/x", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dclose(d);
    H5Sclose(space);
    H5Ldelete(f, "/snapshots/000002/id", H5P_DEFAULT);
    const hsize_t n = 6;
    space = H5Screate_simple(1, &n, nullptr);
    d = H5Dcreate2(f, "/snapshots/000002/id", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dclose(d);
    H5Sclose(space);
  });
  expect_io_error([&] { read_snapshot(path, 0); }, path, {"missing dataset r"});
  expect_io_error([&] { read_snapshot(path, 1); }, path, {"wrong shape of /snapshots/000001/x"});
  expect_io_error([&] { read_last_snapshot(path); }, path, {"wrong type of /snapshots/000002/id"});
  expect_io_error([&] { read_snapshot(path, 7); }, path, {"missing snapshot /snapshots/000007"});
  expect_io_error([&] { read_timeseries(path, "nope"); }, path, {"missing timeseries /timeseries/nope"});
  expect_io_error([&] { read_root_string_attribute(path, "nope"); }, path, {"missing attribute nope"});
  expect_io_error([&] { read_root_string_attribute(path, "dt"); }, path, {"not a string"});

  edit(path, [](hid_t f) { H5Ldelete(f, "/snapshots", H5P_DEFAULT); });
  expect_io_error([&] { count_snapshots(path); }, path, {"missing group snapshots"});
  expect_io_error([&] { OutputFile::append(path); }, path, {"missing group snapshots"});
}

TEST(Errors, NoSnapshotYet) {
  ScratchDir dir;
  const std::string path = dir.file("run.h5");
  OutputFile::create(path, test_attributes(), kColumns).close();
  expect_io_error([&] { read_last_snapshot(path); }, path, {"no snapshot"});
}

}  // namespace
}  // namespace granmix::iotest
