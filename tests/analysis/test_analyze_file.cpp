// The file layer: analyze_file on small synthetic files written with granmix's OutputFile,
// and the /analysis + /summary round trip.
#include "analysis/analyze_file.hpp"

#include "scene/scene.hpp"

#include <io/output_file.hpp>
#include <io/reader.hpp>

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace granmix::analysis;

std::string scratch(const std::string& name) {
  const std::string path = std::string(GRANMIX_ANALYSIS_SCRATCH) + "/" + name;
  std::remove(path.c_str());
  return path;
}

// The bed: a 4 x 4 x 4 lattice of spacing a = 0.025 m in the paper's box (R_V = 0.03 m, so
// each particle sees its face neighbours only), spinning about the (horizontal) z axis
// through the lattice centre with omega(t) = t rad/s. Layers j = 0, 1 are
// small (r = 0.006), j = 2, 3 large (r = 0.014). By the lattice formula of test_mixing.cpp,
// Pi_x = Pi_y = omega C with C = a sqrt(2 [(n-2)^2/36 + 4(n-2)/25 + 1/4] / n^3).
constexpr int kN = 4;
constexpr double kA = 0.025;
constexpr double kY0 = 0.01;  // height of the lowest layer

double lattice_c() {
  const double m = kN - 2;
  return kA * std::sqrt(2 * (m * m / 36 + 4 * m / 25 + 0.25) / (kN * kN * kN));
}

granmix::Snapshot lattice_snapshot(double t) {
  granmix::Snapshot s;
  s.t = t;
  const double c = 0.05 + (kN - 1) * kA / 2, cy = kY0 + (kN - 1) * kA / 2;
  for (int i = 0; i < kN; ++i)
    for (int j = 0; j < kN; ++j)
      for (int k = 0; k < kN; ++k) {
        const double x = 0.05 + i * kA, y = kY0 + j * kA, z = 0.05 + k * kA;
        s.x.insert(s.x.end(), {x, y, z});
        s.v.insert(s.v.end(), {-t * (y - cy), t * (x - c), 0});
        s.w.insert(s.w.end(), {0, 0, 0});
        s.r.push_back(j < 2 ? 0.006 : 0.014);
        s.id.push_back(static_cast<std::int64_t>(s.r.size()) - 1);
      }
  return s;
}

//! A file with the paper scene (window [0, 2] s) and snapshots at t = 0, 1, 2.
std::string write_lattice_file(const std::string& name, int snapshots = 3) {
  const std::string path = scratch(name);
  granmix::RunAttributes attributes;
  attributes.scene = granmix::to_toml(granmix::default_scene({"analysis.window=[0.0, 2.0]"}));
  attributes.version = "test";
  attributes.backend = "serial";
  attributes.dt = 1e-5;
  granmix::OutputOptions options;
  options.write_xdmf = false;
  granmix::OutputFile out = granmix::OutputFile::create(path, attributes, {"t"}, options);
  for (int s = 0; s < snapshots; ++s) {
    out.append_row({double(s)});
    out.write_snapshot(lattice_snapshot(s));
  }
  out.close();
  return path;
}

std::vector<double> read_dataset(const std::string& path, const std::string& name) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t dset = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  const hid_t space = H5Dget_space(dset);
  std::vector<double> values(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  EXPECT_EQ(H5Dread(dset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0) << name;
  H5Sclose(space);
  H5Dclose(dset);
  H5Fclose(file);
  return values;
}

std::vector<double> read_attribute(const std::string& path, const std::string& object, const std::string& name) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t attr = H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  const hid_t space = H5Aget_space(attr);
  std::vector<double> values(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  EXPECT_EQ(H5Aread(attr, H5T_NATIVE_DOUBLE, values.data()), 0) << object << " " << name;
  H5Sclose(space);
  H5Aclose(attr);
  H5Fclose(file);
  return values;
}

TEST(AnalyzeFile, LatticeSeriesAndSummary) {
  const std::string path = write_lattice_file("lattice.h5");
  const AnalysisResult a = analyze_file(path);
  const double c = lattice_c();
  ASSERT_EQ(a.series.size(), 3u);
  // Columns of edge >= 2 r_max = 0.03 on [0, 0.2]: 6 of 0.0333 m per axis. Every column the
  // lattice reaches is topped by a large particle of its top layer: H_PB = kY0 + 3 a + 0.014.
  const double h = kY0 + 3 * kA + 0.014;
  for (int s = 0; s < 3; ++s) {
    SCOPED_TRACE(s);
    EXPECT_EQ(a.series.t[s], s);
    EXPECT_NEAR(a.series.rows[s].Pi_x, s * c, 1e-12 * c);
    EXPECT_NEAR(a.series.rows[s].Pi_y, s * c, 1e-12 * c);
    EXPECT_NEAR(a.series.rows[s].Pi_z, 0, 1e-12 * c);
    EXPECT_NEAR(a.series.rows[s].Pi, std::sqrt(2.0) * s * c, 1e-12 * c);
    EXPECT_NEAR(a.series.rows[s].H_PB, h, 1e-15);
    EXPECT_NEAR(a.series.rows[s].Y_small, (kY0 + 0.5 * kA) / h, 1e-14);
    EXPECT_NEAR(a.series.rows[s].Y_large, (kY0 + 2.5 * kA) / h, 1e-14);
    EXPECT_NEAR(a.series.rows[s].Y_all, (kY0 + 1.5 * kA) / h, 1e-14);
  }
  // Pi_x^2 = c^2 t^2 at t = 0, 1, 2: trapezoids 0.5 + 2.5 = 3 c^2 over 2 s: P_B_x = c sqrt(1.5).
  EXPECT_NEAR(a.summary.P_B_x, c * std::sqrt(1.5), 1e-12 * c);
  EXPECT_NEAR(a.summary.P_B_y, c * std::sqrt(1.5), 1e-12 * c);
  EXPECT_NEAR(a.summary.P_B, c * std::sqrt(3.0), 1e-12 * c);
  EXPECT_EQ(a.summary.t1, 0.0);
  EXPECT_EQ(a.summary.t2, 2.0);
  EXPECT_EQ(a.params.rv, 0.03);
  EXPECT_EQ(a.window[1], 2.0);
}

TEST(AnalyzeFile, WindowAndRvOverrides) {
  const std::string path = write_lattice_file("overrides.h5");
  const double c = lattice_c();
  // [1, 2]: (c^2 + 4 c^2) / 2 over 1 s.
  const AnalysisResult w = analyze_file(path, std::array<double, 2>{1, 2});
  EXPECT_NEAR(w.summary.P_B_x, c * std::sqrt(2.5), 1e-12 * c);
  EXPECT_EQ(w.window[0], 1.0);
  // R_V below the spacing: every particle is alone, V_i = v_i, no fluctuation.
  const AnalysisResult r = analyze_file(path, std::nullopt, 0.02);
  EXPECT_EQ(r.params.rv, 0.02);
  EXPECT_EQ(r.series.rows[2].Pi, 0.0);
  EXPECT_EQ(r.summary.P_B, 0.0);
  EXPECT_THROW(analyze_file(path, std::array<double, 2>{1.5, 3}), std::invalid_argument);
}

TEST(AnalyzeFile, SkipsGapInSnapshotNumbering) {
  const std::string path = write_lattice_file("gap.h5", 4);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(H5Ldelete(file, "/snapshots/000001", H5P_DEFAULT), 0);
  H5Fclose(file);
  const AnalysisResult a = analyze_file(path, std::array<double, 2>{0, 3});
  EXPECT_EQ(a.series.t, (std::vector<double>{0, 2, 3}));
}

TEST(AnalyzeFile, ReportsFileProblems) {
  EXPECT_THROW(analyze_file(scratch("missing.h5")), granmix::IoError);
  const std::string empty = write_lattice_file("empty.h5", 0);
  EXPECT_THROW(analyze_file(empty), granmix::IoError);
  const std::string one = write_lattice_file("one.h5", 1);
  EXPECT_THROW(analyze_file(one), std::invalid_argument);  // one snapshot: no P_B
}

TEST(WriteAnalysis, RoundTripAndRewrite) {
  const std::string path = write_lattice_file("roundtrip.h5");
  AnalysisResult a = analyze_file(path);
  write_analysis(path, a);
  EXPECT_EQ(read_dataset(path, "/analysis/t"), a.series.t);
  const std::pair<const char*, double StateAnalysis::*> columns[] = {
      {"Pi", &StateAnalysis::Pi},       {"Pi_x", &StateAnalysis::Pi_x},       {"Pi_y", &StateAnalysis::Pi_y},
      {"Pi_z", &StateAnalysis::Pi_z},   {"Y_small", &StateAnalysis::Y_small}, {"Y_large", &StateAnalysis::Y_large},
      {"Y_all", &StateAnalysis::Y_all}, {"H_PB", &StateAnalysis::H_PB}};
  for (const auto& [name, member] : columns) {
    EXPECT_EQ(read_dataset(path, std::string("/analysis/") + name), a.series.column(member)) << name;
  }
  EXPECT_EQ(read_attribute(path, "/summary", "P_B_snapshots"), std::vector<double>{a.summary.P_B});
  EXPECT_EQ(read_attribute(path, "/summary", "P_B_x_snapshots"), std::vector<double>{a.summary.P_B_x});
  EXPECT_EQ(read_attribute(path, "/summary", "P_B_y_snapshots"), std::vector<double>{a.summary.P_B_y});
  EXPECT_EQ(read_attribute(path, "/summary", "P_B_z_snapshots"), std::vector<double>{a.summary.P_B_z});
  EXPECT_EQ(read_attribute(path, "/summary", "t1_snapshots"), std::vector<double>{0.0});
  EXPECT_EQ(read_attribute(path, "/summary", "t2_snapshots"), std::vector<double>{2.0});
  EXPECT_EQ(read_attribute(path, "/summary", "rv_snapshots"), std::vector<double>{0.03});
  EXPECT_EQ(read_attribute(path, "/summary", "window_snapshots"), (std::vector<double>{0.0, 2.0}));
  EXPECT_EQ(read_attribute(path, "/summary", "samples_snapshots"), std::vector<double>{3.0});

  // A second analysis replaces the first: shorter series, new summary, no stale rows.
  AnalysisResult b = analyze_file(path, std::array<double, 2>{1, 2});
  b.series.t.pop_back();
  b.series.rows.pop_back();
  write_analysis(path, b);
  EXPECT_EQ(read_dataset(path, "/analysis/t"), (std::vector<double>{0, 1}));
  EXPECT_EQ(read_dataset(path, "/analysis/H_PB").size(), 2u);
  EXPECT_EQ(read_attribute(path, "/summary", "t1_snapshots"), std::vector<double>{1.0});
  EXPECT_EQ(read_attribute(path, "/summary", "P_B_snapshots"), std::vector<double>{b.summary.P_B});

  // The rest of the file is intact and granmix can still read and continue it.
  EXPECT_EQ(granmix::count_snapshots(path), 3u);
  EXPECT_EQ(granmix::read_timeseries(path, "t"), (std::vector<double>{0, 1, 2}));
  {
    granmix::OutputOptions options;
    options.write_xdmf = false;
    granmix::OutputFile out = granmix::OutputFile::append(path, options);
    out.append_row({3});
    out.write_snapshot(lattice_snapshot(3));
    out.close();
  }
  EXPECT_EQ(granmix::count_snapshots(path), 4u);
  EXPECT_EQ(read_dataset(path, "/analysis/t"), (std::vector<double>{0, 1}));
  EXPECT_THROW(write_analysis(scratch("missing.h5"), a), granmix::IoError);
}

}  // namespace
