#pragma once
// A tiny study for the study tests: 30 particles of the paper scene, a short settle, three
// friction values and a Hooke/Hertz pair whose Hooke run is a duplicate of mu_0.5.
#include <string>

namespace granmix::studytest {

inline const char* kTinyStudy = R"(
[study]
name = "tiny"
set = { "particles.count" = 30, "time.duration" = 0.04, "output.snapshot_interval" = 0.02, "analysis.window" = [0.0, 100.0] }

[settle]
set = { "time.settle" = 0.02 }

[[sweep]]
name = "mu"
vary = { "material.friction" = [0.2, 0.5, 1.0] }

[[sweep]]
name = "law"
vary = { "contact.normal" = ["hooke", "hertz"], "material.friction" = [0.5] }

[[figure]]
name = "pi_mu"
kind = "pi"
runs = ["mu_0.2", "mu_1.0"]

[[figure]]
name = "Y_mu"
kind = "Y"
runs = ["mu_0.2", "mu_1.0"]
columns = ["small", "large"]

[[figure]]
name = "fit_mu"
kind = "fit"
runs = ["mu_0.2", "mu_0.5", "mu_1.0"]
x = "material.friction"

[[figure]]
name = "table_law"
kind = "table"
runs = ["law_hooke_0.5", "law_hertz_0.5"]
rows = "material.friction"
columns = "contact.normal"

[[figure]]
name = "view"
kind = "particles"
runs = ["mu_0.5"]
times = [0.0, 0.04]
)";

}  // namespace granmix::studytest

#include <driver/run_results.hpp>
#include <io/io_error.hpp>
#include <io/reader.hpp>
#include <io/summary.hpp>

#include <gtest/gtest.h>

#include "app_test_support.hpp"

#include <cstring>
#include <map>
#include <sstream>
#include <vector>

namespace granmix::studytest {

//! Bitwise the same run results: every /timeseries column, the /summary results and arrays,
//! and every snapshot's state. a and b are two outputs of the same run.
inline void expect_same_output(const std::string& a, const std::string& b) {
  SCOPED_TRACE(a + " against " + b);
  const auto columns = timeseries_columns(a);
  ASSERT_EQ(columns, timeseries_columns(b));
  auto same = [](const std::vector<double>& x, const std::vector<double>& y) {
    return x.size() == y.size() && (x.empty() || std::memcmp(x.data(), y.data(), x.size() * sizeof(double)) == 0);
  };
  for (const auto& c : columns) EXPECT_TRUE(same(read_timeseries(a, c), read_timeseries(b, c))) << c;
  std::vector<std::string> names;
  for (const auto& f : run_result_fields()) names.push_back(f.name);
  const auto sa = read_summary(a, {"P_B", "t1", "t2"}, names), sb = read_summary(b, {"P_B", "t1", "t2"}, names);
  ASSERT_TRUE(sa && sb);
  for (std::size_t i = 0; i < sa->size(); ++i) {
    const double x = (*sa)[i], y = (*sb)[i];
    EXPECT_TRUE(std::memcmp(&x, &y, sizeof x) == 0) << "/summary value " << i << ": " << x << " against " << y;
  }
  for (const char* arr : {"P_B_per_stroke", "stroke_t1", "Pi_mean_per_stroke"})
    EXPECT_TRUE(same(read_summary_array(a, arr).value_or(std::vector<double>{}),
                     read_summary_array(b, arr).value_or(std::vector<double>{})))
        << arr;
  auto snapshots_of = [](const std::string& file) {  // none: a results copy of a run no figure shows
    try {
      return snapshot_indices(file);
    } catch (const IoError&) {
      return std::vector<std::size_t>{};
    }
  };
  const auto indices = snapshots_of(a);
  ASSERT_EQ(indices, snapshots_of(b));
  for (const std::size_t k : indices) {
    const Snapshot x = read_snapshot(a, k), y = read_snapshot(b, k);
    EXPECT_TRUE(same(x.x, y.x) && same(x.v, y.v) && same(x.w, y.w) && x.t == y.t) << "snapshot " << k;
  }
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

//! One CSV line's cells (RFC 4180 quoting: "a, b" and "" inside quotes).
inline std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      out.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

//! summary.csv as run name -> column -> cell.
inline std::map<std::string, std::map<std::string, std::string>> read_csv(const std::string& path) {
  const auto lines = lines_of(apptest::read_text(path));
  std::map<std::string, std::map<std::string, std::string>> rows;
  if (lines.empty()) return rows;
  const auto header = cells_of(lines[0]);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto cells = cells_of(lines[i]);
    EXPECT_EQ(cells.size(), header.size()) << lines[i];
    for (std::size_t c = 0; c < header.size() && c < cells.size(); ++c) rows[cells[0]][header[c]] = cells[c];
  }
  return rows;
}

}  // namespace granmix::studytest
