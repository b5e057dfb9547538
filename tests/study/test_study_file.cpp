// The study file: sweep expansion, duplicate removal, and bad files (exit code 2 naming the key).
#include "app_test_support.hpp"
#include "study_test_support.hpp"

#include <scene/scene.hpp>
#include <study/study_file.hpp>
#include <study/study_job.hpp>

#include <scene/input_error.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace granmix {
namespace {

using apptest::run_granmix;
using apptest::scratch_dir;
using apptest::write_text;

std::vector<std::string> names(const study::StudySpec& s) {
  std::vector<std::string> out;
  for (const auto& r : s.runs) out.push_back(r.name);
  return out;
}

TEST(StudyFile, SweepsExpandToOneRunPerValueAndPerCombination) {
  const auto s = study::parse_study(R"(
[[run]]
name = "base"
[[sweep]]
name = "mu"
set = { "material.density" = 900 }
vary = { "material.friction" = [0.2, 0.35] }
[[sweep]]
name = "law"
vary = { contact = { normal = ["hooke", "hertz"] }, "material.friction" = [0.5, 0.8] }
)",
                                    "inline.toml", ".");
  EXPECT_EQ(names(s), (std::vector<std::string>{"base", "mu_0.2", "mu_0.35", "law_hooke_0.5", "law_hooke_0.8",
                                                "law_hertz_0.5", "law_hertz_0.8"}));
  // The sweep's fixed keys come first, then the swept one.
  ASSERT_EQ(s.runs[2].overrides.size(), 2u);
  EXPECT_EQ(s.runs[2].overrides[0].text(), "material.density=900");
  EXPECT_EQ(s.runs[2].overrides[1].text(), "material.friction=0.35");
  // Nested tables and dotted keys name the same scene key; strings stay TOML strings.
  EXPECT_EQ(s.runs[5].overrides[0].text(), "contact.normal=\"hertz\"");
  EXPECT_EQ(s.runs[5].overrides[1].text(), "material.friction=0.5");
  EXPECT_TRUE(s.scene_file.empty());  // the built-in paper scene
}

TEST(StudyFile, IdenticalScenesRunOnceUnderTheFirstName) {
  const std::string dir = scratch_dir();
  write_text(dir + "/tiny.toml", studytest::kTinyStudy);
  study::StudyOptions o;
  o.study_file = dir + "/tiny.toml";
  o.out_dir = dir + "/out";
  const study::StudyPlan plan = study::plan_study(o);
  ASSERT_EQ(plan.runs.size(), 4u);  // 5 named: law_hooke_0.5 is mu_0.5
  EXPECT_EQ(plan.runs[1].name, "mu_0.5");
  EXPECT_EQ(plan.runs[1].aliases, (std::vector<std::string>{"law_hooke_0.5"}));
  EXPECT_EQ(plan.runs[3].name, "law_hertz_0.5");
  // A value equal to the base scene's is the base run too: density 700 is paper.toml's.
  write_text(dir + "/base.toml", R"(
[[run]]
name = "base"
[[sweep]]
name = "rho"
vary = { "material.density" = [500, 700.0] }
[[sweep]]
name = "mu"
vary = { "material.friction" = [0.5] }
)");
  o.study_file = dir + "/base.toml";
  const study::StudyPlan base = study::plan_study(o);
  ASSERT_EQ(base.runs.size(), 2u);
  EXPECT_EQ(base.runs[0].name, "base");
  EXPECT_EQ(base.runs[0].aliases, (std::vector<std::string>{"rho_700.0", "mu_0.5"}));
  EXPECT_EQ(base.runs[1].name, "rho_500");
  EXPECT_NE(study::run_fingerprint(base, base.runs[0], "bed"), study::run_fingerprint(base, base.runs[1], "bed"));
  EXPECT_NE(study::run_fingerprint(base, base.runs[0], "bed"), study::run_fingerprint(base, base.runs[0], "other bed"));
  EXPECT_EQ(base.parameter_keys, (std::vector<std::string>{"material.density", "material.friction"}));
}

TEST(StudyFile, MembersAreRunsOfTheirOwnAndContinuationsFollowTheirBases) {
  const std::string dir = scratch_dir();
  write_text(dir + "/ens.toml", R"(
[study]
members = 3
set = { "ensemble.velocity_perturbation" = 1e-9 }
[[run]]
name = "long"
continues = "mu_0.5"
members = 2
set = { "time.duration" = 80.0 }
[[sweep]]
name = "mu"
vary = { "material.friction" = [0.2, 0.5] }
[[sweep]]
name = "law"
members = 2
vary = { "contact.normal" = ["hooke"], "material.friction" = [0.5] }
)");
  study::StudyOptions o;
  o.study_file = dir + "/ens.toml";
  o.out_dir = dir + "/out";
  const study::StudyPlan plan = study::plan_study(o);
  EXPECT_TRUE(plan.ensembles);
  std::vector<std::string> names;
  for (const auto& r : plan.runs) names.push_back(r.name);
  // The runs from the bed first; a base's members before its continuations.
  EXPECT_EQ(names, (std::vector<std::string>{"mu_0.2_m1", "mu_0.2_m2", "mu_0.2_m3", "mu_0.5_m1", "mu_0.5_m2",
                                             "mu_0.5_m3", "long_m1", "long_m2"}));
  for (int m = 0; m < 3; ++m) EXPECT_EQ(plan.runs[static_cast<std::size_t>(m)].member, m + 1);
  // law_hooke_0.5's two members are mu_0.5's first two: aliases, and its setting shares them.
  EXPECT_EQ(plan.runs[3].aliases, (std::vector<std::string>{"law_hooke_0.5_m1"}));
  ASSERT_EQ(plan.settings.size(), 4u);
  EXPECT_EQ(plan.settings[2].name, "law_hooke_0.5");
  EXPECT_EQ(plan.settings[2].runs, (std::vector<std::size_t>{3, 4}));
  EXPECT_EQ(plan.settings[3].name, "long");
  // Members differ by their ensemble.member alone.
  EXPECT_NE(plan.runs[0].scene_toml, plan.runs[1].scene_toml);
  EXPECT_NE(plan.runs[0].scene_toml.find("member = 1"), std::string::npos);
  // A continuation restarts its base's member to its own time.duration.
  EXPECT_EQ(plan.runs[6].continues, std::optional<std::size_t>(3));
  EXPECT_EQ(plan.runs[7].continues, std::optional<std::size_t>(4));
  EXPECT_EQ(plan.runs[6].continue_overrides, (std::vector<std::string>{"time.duration=80.0"}));
  EXPECT_TRUE(plan.runs[6].run_args.empty());
  EXPECT_NE(study::run_fingerprint(plan, plan.runs[6], "bed"), study::run_fingerprint(plan, plan.runs[3], "bed"));
  // --only: a setting is its members, a member itself.
  EXPECT_EQ(study::select_runs(plan, {"law_hooke_0.5"}), (std::vector<std::size_t>{3, 4}));
  EXPECT_EQ(study::select_runs(plan, {"long_m2", "mu_0.2"}), (std::vector<std::size_t>{0, 1, 2, 7}));
  EXPECT_THROW(study::select_runs(plan, {"mu_0.3"}), InputError);
}

// The mixing indices' figures: kind "lacey" (M(t)), and "series" of any /timeseries column by name.
TEST(StudyFile, FiguresOfTheMixingIndices) {
  const auto s = study::parse_study(R"(
[[run]]
name = "a"
[[figure]]
name = "m"
kind = "lacey"
runs = ["a"]
[[figure]]
name = "nn"
kind = "series"
column = "NNM"
runs = ["a"]
)",
                                    "inline.toml", ".");
  ASSERT_EQ(s.figures.size(), 2u);
  EXPECT_EQ(s.figures[0].kind, "lacey");
  EXPECT_EQ(s.figures[1].kind, "series");
  EXPECT_EQ(s.figures[1].column, "NNM");
}

struct BadStudy {
  const char* what;
  const char* text;
  const char* key;  // the message must name it
};

TEST(StudyFile, BadStudyFilesExitWith2NamingTheKey) {
  const std::string dir = scratch_dir();
  const std::vector<BadStudy> cases{
      {"unknown key in a run", "[[run]]\nname = \"a\"\nsett = { \"material.friction\" = 0.2 }\n", "run[0].sett"},
      {"unknown table", "[runs]\nname = \"a\"\n", "runs"},
      {"run without a name", "[[run]]\nset = { \"material.friction\" = 0.2 }\n", "run[0].name"},
      {"bad scene value", "[[run]]\nname = \"a\"\nset = { \"material.friction\" = -1.0 }\n", "material.friction"},
      {"not a scene key", "[[run]]\nname = \"a\"\nset = { friction = 0.2 }\n", "run[0].set.friction"},
      {"unknown scene key", "[[run]]\nname = \"a\"\nset = { \"material.frction\" = 0.2 }\n", "material.frction"},
      {"empty sweep", "[[sweep]]\nname = \"mu\"\nvary = { \"material.friction\" = [] }\n",
       "sweep[0].vary.material.friction"},
      {"repeated name",
       "[[run]]\nname = \"mu_0.2\"\n[[sweep]]\nname = \"mu\"\nvary = { \"material.friction\" = [0.2] }\n", "mu_0.2"},
      {"figure of an unknown run", "[[run]]\nname = \"a\"\n[[figure]]\nname = \"f\"\nkind = \"pi\"\nruns = [\"b\"]\n",
       "figure[0].runs"},
      {"figure kind", "[[run]]\nname = \"a\"\n[[figure]]\nname = \"f\"\nkind = \"pie\"\nruns = [\"a\"]\n",
       "figure[0].kind"},
      {"series without its column",
       "[[run]]\nname = \"a\"\n[[figure]]\nname = \"f\"\nkind = \"series\"\nruns = [\"a\"]\n", "figure[0].column"},
      {"series of no column",
       "[[run]]\nname = \"a\"\n[[figure]]\nname = \"f\"\nkind = \"series\"\nruns = [\"a\"]\ncolumn = \"Lacy\"\n",
       "allowed: kinetic_energy"},
      {"lacey with a column",
       "[[run]]\nname = \"a\"\n[[figure]]\nname = \"f\"\nkind = \"lacey\"\nruns = [\"a\"]\ncolumn = \"NNM\"\n",
       "figure[0].column"},
      {"no settle", "[settle]\nset = { \"time.settle\" = 0.0 }\n[[run]]\nname = \"a\"\n", "time.settle"},
      {"no runs", "[study]\nname = \"x\"\n", "run"},
      {"TOML syntax", "[[run]\nname = \"a\"\n", "bad.toml:1"},
      {"members 0", "[study]\nmembers = 0\n[[run]]\nname = \"a\"\n", "study.members"},
      {"members of an unperturbed scene", "[study]\nmembers = 2\n[[run]]\nname = \"a\"\n", "velocity_perturbation"},
      {"continues an unknown run", "[[run]]\nname = \"a\"\ncontinues = \"b\"\nset = { \"time.duration\" = 50.0 }\n",
       "run.a.continues"},
      {"a continuation that changes physics",
       "[[run]]\nname = \"b\"\n[[run]]\nname = \"a\"\ncontinues = \"b\"\nset = { \"material.friction\" = 0.2 }\n",
       "run[1].set.material.friction"},
      {"a continuation without its duration", "[[run]]\nname = \"b\"\n[[run]]\nname = \"a\"\ncontinues = \"b\"\n",
       "run[1].set"},
      {"more members than the base",
       "[[run]]\nname = \"b\"\n[[run]]\nname = \"a\"\ncontinues = \"b\"\nmembers = 2\n"
       "set = { \"time.duration\" = 50.0 }\n",
       "run.a.continues"},
  };
  for (const BadStudy& c : cases) {
    SCOPED_TRACE(c.what);
    write_text(dir + "/bad.toml", c.text);
    const auto r = run_granmix({"study", dir + "/bad.toml", "-o", dir + "/out"});
    EXPECT_EQ(r.rc, 2) << r.err;
    EXPECT_NE(r.err.find(c.key), std::string::npos) << r.err;
  }
  const auto missing = run_granmix({"study", dir + "/none.toml"});
  EXPECT_EQ(missing.rc, 2);
  EXPECT_NE(missing.err.find("none.toml"), std::string::npos) << missing.err;
  // Nothing was run for a bad file.
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/bed.h5"));
}

}  // namespace
}  // namespace granmix
