//! The file and its XDMF sidecar checked by an independent reader (h5py, xml.etree), also
//! while the writer still has the file open.
#include "io_test_support.hpp"

#include <io/xdmf.hpp>

#include <gtest/gtest.h>

#include <fstream>

namespace granmix::iotest {
namespace {

// Without h5py these tests skip, except under CI=true, where they fail (h5py_or_ci_failure).
#define SKIP_WITHOUT_H5PY() \
  if (!h5py_or_ci_failure()) GTEST_SKIP() << "no python3 with h5py found at configure time (GRANMIX_H5PY_PYTHON)"

TEST(IndependentReader, H5pyAcceptsFinishedFile) {
  SKIP_WITHOUT_H5PY();
  ScratchDir dir;
  const std::string path = dir.file("run.h5");
  write_synthetic_file(path, 3, 30, 40);
  std::string messages;
  EXPECT_EQ(run_h5py_check(path, 3, 30, 40, true, &messages), 0) << messages;
}

TEST(IndependentReader, CheckScriptDetectsWrongExpectations) {
  // Guards against a check script that passes everything.
  SKIP_WITHOUT_H5PY();
  ScratchDir dir;
  const std::string path = dir.file("run.h5");
  write_synthetic_file(path, 2, 10, 8);
  std::string messages;
  EXPECT_EQ(run_h5py_check(path, 3, 10, 8, true, &messages), 1) << messages;
  EXPECT_EQ(run_h5py_check(path, 2, 11, 8, true, &messages), 1) << messages;
  EXPECT_EQ(run_h5py_check(path, 2, 10, 9, true, &messages), 1) << messages;
}

TEST(IndependentReader, H5pyReadsWhileWriterIsOpen) {
  SKIP_WITHOUT_H5PY();
  ScratchDir dir;
  const std::string path = dir.file("live.h5");
  OutputFile out = OutputFile::create(path, test_attributes(), kColumns);
  std::string messages;
  EXPECT_EQ(run_h5py_check(path, 0, 0, 0, true, &messages), 0) << messages;
  for (int s = 0; s < 2; ++s) {
    for (int k = 0; k < 3; ++k) out.append_row(synthetic_row(3 * s + k));
    out.write_snapshot(synthetic_time(s), synthetic_store(12, s));
    EXPECT_EQ(run_h5py_check(path, s + 1, 12, 3 * (s + 1), true, &messages), 0) << "after snapshot " << s << messages;
  }
  out.append_row(synthetic_row(6));
  out.flush();
  EXPECT_EQ(run_h5py_check(path, 2, 12, 7, true, &messages), 0) << "after flush" << messages;
}

TEST(Xdmf, ReferencesTheH5ByBareName) {
  const std::string text = xdmf_document("run.h5", {{0, 0.0, 5, {}, {}}, {1, 0.25, 5, {}, {}}});
  EXPECT_NE(text.find(">run.h5:/snapshots/000001/x<"), std::string::npos) << text;
  EXPECT_NE(text.find("<Time Value=\"0.25\"/>"), std::string::npos) << text;
  EXPECT_EQ(xdmf_path_for("/some/dir/run.h5"), "/some/dir/run.xdmf");
  EXPECT_EQ(xdmf_path_for("out"), "out.xdmf");
}

TEST(Xdmf, SidecarWrittenWithFile) {
  ScratchDir dir;
  const std::string path = dir.file("run.h5");
  write_synthetic_file(path, 2, 3, 0);
  const std::string text = read_file(dir.file("run.xdmf"));
  EXPECT_NE(text.find("run.h5:/snapshots/000001/r"), std::string::npos) << text;
  EXPECT_EQ(text.find(dir.path()), std::string::npos) << "the sidecar should not hold the folder: " << text;
  EXPECT_FALSE(std::ifstream(dir.file("run.xdmf.tmp")).good());
}

TEST(Xdmf, CanBeTurnedOff) {
  ScratchDir dir;
  OutputOptions options;
  options.write_xdmf = false;
  write_synthetic_file(dir.file("run.h5"), 1, 3, 0, options);
  EXPECT_FALSE(std::ifstream(dir.file("run.xdmf")).good());
}

}  // namespace
}  // namespace granmix::iotest
