// summary.csv's parameter columns against what each run actually ran: the CSV takes them from
// the study's plan, so here every run's resolved scene (the /scene attribute of its output,
// written by the run itself) is parsed and compared with its row, the study's common
// overrides are checked to have arrived, the runs are checked to differ (their last
// snapshots), and every run to have started from the settled bed (its first snapshot is the
// bed's last, bitwise).
#include "app_test_support.hpp"
#include "study_test_support.hpp"

#include <io/reader.hpp>
#include <scene/scene.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace granmix {
namespace {

using apptest::read_text;
using apptest::run_granmix;
using apptest::scratch_dir;
using apptest::write_text;

//! summary.csv as run name -> column -> cell (the tiny study's cells hold no quotes or commas).
std::map<std::string, std::map<std::string, std::string>> read_csv(const std::string& path) {
  std::istringstream in(read_text(path));
  std::vector<std::string> header;
  std::map<std::string, std::map<std::string, std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells(1);
    for (char c : line) {
      if (c == ',')
        cells.emplace_back();
      else if (c != '"')
        cells.back() += c;
    }
    if (header.empty()) {
      header = cells;
      continue;
    }
    EXPECT_EQ(cells.size(), header.size()) << line;
    for (std::size_t k = 0; k < header.size() && k < cells.size(); ++k) rows[cells[0]][header[k]] = cells[k];
  }
  return rows;
}

const char* law_name(NormalLaw law) { return law == NormalLaw::hertz ? "hertz" : "hooke"; }

TEST(StudyScenes, EveryRunRanTheParametersOfItsCsvRow) {
  const std::string dir = scratch_dir();
  // Without re-settling (time.resettle = 0), so that every run's t = 0 is the bed itself even
  // where its friction or contact law differs from the bed's.
  std::string study = studytest::kTinyStudy;
  const std::string common = "\"analysis.window\" = [0.0, 100.0] }";
  ASSERT_NE(study.find(common), std::string::npos);
  study.replace(study.find(common), common.size(), "\"analysis.window\" = [0.0, 100.0], \"time.resettle\" = 0 }");
  write_text(dir + "/tiny.toml", study);
  const auto r = run_granmix(
      {"study", dir + "/tiny.toml", "--jobs", "2", "--threads-per-job", "1", "-o", dir + "/out", "--no-figures"});
  ASSERT_EQ(r.rc, 0) << r.out << r.err;
  const auto csv = read_csv(dir + "/out/summary.csv");
  ASSERT_EQ(csv.size(), 4u);
  const Snapshot bed = read_last_snapshot(dir + "/out/bed.h5");
  ASSERT_EQ(bed.size(), 30u);

  std::set<double> frictions;
  std::set<std::string> laws;
  std::map<std::string, std::vector<double>> last_x;
  for (const auto& [name, row] : csv) {
    SCOPED_TRACE(name);
    const std::string out = dir + "/out/runs/" + name + ".h5";
    ASSERT_TRUE(std::filesystem::exists(out));
    const Scene s = parse_scene(read_root_string_attribute(out, "scene"), {}, out + ":/scene");
    // The row's parameters (the plan) are the run's.
    ASSERT_TRUE(row.count("material.friction") && row.count("contact.normal"));
    EXPECT_EQ(s.material.friction, std::stod(row.at("material.friction")));
    EXPECT_EQ(law_name(s.contact_normal), row.at("contact.normal"));
    frictions.insert(s.material.friction);
    laws.insert(law_name(s.contact_normal));
    // The study's common overrides ([study] set) arrived too.
    EXPECT_EQ(s.particles.count, 30);
    EXPECT_EQ(s.time.duration, 0.04);
    EXPECT_EQ(s.output.snapshot_interval, 0.02);
    // Started from the settled bed, not from an insertion of its own.
    const Snapshot first = read_snapshot(out, 0);
    EXPECT_EQ(first.x, bed.x);
    EXPECT_EQ(first.id, bed.id);
    last_x[name] = read_last_snapshot(out).x;
  }
  // The runs differ: three frictions, two laws, and four different end states.
  EXPECT_EQ(frictions, (std::set<double>{0.2, 0.5, 1.0}));
  EXPECT_EQ(laws, (std::set<std::string>{"hooke", "hertz"}));
  for (auto a = last_x.begin(); a != last_x.end(); ++a)
    for (auto b = std::next(a); b != last_x.end(); ++b)
      EXPECT_NE(a->second, b->second) << a->first << " and " << b->first << " ended in the same state";
}

}  // namespace
}  // namespace granmix
