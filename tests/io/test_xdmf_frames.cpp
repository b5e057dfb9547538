// The box and the bar a snapshot records (box_lo, box_hi, bar_lo, bar_hi) round-trip through
// the file, and the XDMF sidecar draws them as their own temporal collections, one grid per
// snapshot where the snapshot says they stood; append rebuilds the same sidecar from the file.
#include "io_test_support.hpp"

#include <io/reader.hpp>
#include <io/xdmf.hpp>

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace granmix::iotest {
namespace {

constexpr int kN = 5;

//! The bar 0.04 x 0.05 x 0.2 m, its left face at 0.03 + 0.01 s at snapshot s.
AlignedBox bar_at(int s) { return AlignedBox{{0.03 + 0.01 * s, 0, 0}, {0.07 + 0.01 * s, 0.05, 0.2}}; }
const AlignedBox kBox{{0, 0, 0}, {0.2, 0.4, 0.2}};

Snapshot framed(int s, bool with_bar = true) {
  Snapshot snap = make_snapshot(synthetic_time(s), synthetic_store(kN, s));
  snap.box = kBox;
  if (with_bar) snap.bar = bar_at(s);
  return snap;
}

void write_framed_file(const std::string& path, int snapshots, bool with_bar = true) {
  OutputFile out = OutputFile::create(path, test_attributes(), kColumns);
  for (int s = 0; s < snapshots; ++s) {
    out.append_row(synthetic_row(s));
    out.write_snapshot(framed(s, with_bar));
  }
  out.close();
}

TEST(XdmfFrames, BoxAndBarRoundTripThroughTheSnapshot) {
  ScratchDir dir;
  const std::string path = dir.file("frames.h5");
  write_framed_file(path, 3);
  for (int s = 0; s < 3; ++s) {
    const Snapshot back = read_snapshot(path, s);
    ASSERT_TRUE(back.box && back.bar) << s;
    EXPECT_EQ(back.box->lo, kBox.lo);
    EXPECT_EQ(back.box->hi, kBox.hi);
    EXPECT_EQ(back.bar->lo, bar_at(s).lo) << s;
    EXPECT_EQ(back.bar->hi, bar_at(s).hi) << s;
  }
}

TEST(XdmfFrames, SidecarHasTheBarWhereEachSnapshotRecordsIt) {
  ScratchDir dir;
  const std::string path = dir.file("frames.h5");
  write_framed_file(path, 3);
  const std::string xdmf = read_file(xdmf_path_for(path));
  EXPECT_NE(xdmf.find("<Grid Name=\"box\" GridType=\"Collection\" CollectionType=\"Temporal\">"), std::string::npos);
  EXPECT_NE(xdmf.find("<Grid Name=\"bar\" GridType=\"Collection\" CollectionType=\"Temporal\">"), std::string::npos);
  // Snapshot 2: the bar's lower z face starts at its lower left corner (0.05, 0, 0).
  const auto grid = xdmf.find("<Grid Name=\"bar_000002\"");
  ASSERT_NE(grid, std::string::npos) << xdmf;
  EXPECT_NE(xdmf.find("<Time Value=\"1\"/>", grid), std::string::npos);
  std::ostringstream first_two;  // written with 17 digits: every double reads back exactly
  first_two.precision(17);
  first_two << ">" << bar_at(2).lo[0] << " 0 0 " << bar_at(2).hi[0] << " 0 0 ";
  EXPECT_NE(xdmf.find(first_two.str(), grid), std::string::npos) << first_two.str() << "\n" << xdmf.substr(grid, 800);
  if (have_h5py()) {
    std::string messages;
    EXPECT_EQ(run_h5py_check(path, 3, kN, 3, true, &messages), 0) << messages;
  }
}

TEST(XdmfFrames, AppendRebuildsTheSameSidecarFromTheFile) {
  ScratchDir dir;
  const std::string path = dir.file("frames.h5");
  write_framed_file(path, 2);
  const std::string before = read_file(xdmf_path_for(path));
  {
    OutputFile out = OutputFile::append(path);
    EXPECT_EQ(read_file(xdmf_path_for(path)), before);
    out.append_row(synthetic_row(2));
    out.write_snapshot(framed(2));
    out.close();
  }
  std::string all_three;
  {
    ScratchDir other;
    write_framed_file(other.file("frames.h5"), 3);
    all_three = read_file(xdmf_path_for(other.file("frames.h5")));
  }
  EXPECT_EQ(read_file(xdmf_path_for(path)), all_three);
}

TEST(XdmfFrames, NoBarRecordedNoBarCollection) {
  ScratchDir dir;
  const std::string path = dir.file("nobar.h5");
  write_framed_file(path, 2, false);
  const std::string xdmf = read_file(xdmf_path_for(path));
  EXPECT_NE(xdmf.find("<Grid Name=\"box\""), std::string::npos);
  EXPECT_EQ(xdmf.find("<Grid Name=\"bar\""), std::string::npos);
  if (have_h5py()) {
    std::string messages;
    EXPECT_EQ(run_h5py_check(path, 2, kN, 2, true, &messages), 0) << messages;
  }
  // A snapshot without either: the document is the particles' alone, as before.
  EXPECT_EQ(xdmf_document("x.h5", {{0, 0.0, 3, std::nullopt, std::nullopt}}).find("box"), std::string::npos);
}

}  // namespace
}  // namespace granmix::iotest
