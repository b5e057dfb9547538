// Parsing good scenes: every key, the defaults, overrides, the writer's round trip, the
// built-in scene and the shipped scene files.
#include "scene_test_util.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace granmix::test {
namespace {

// Every key with a value that differs from its default (and from the paper's).
const char* kFullScene = R"(
[domain]
min = [-1, -2.5, 0.125]
max = [3, 4, 5.5]
walls = ["z+", "x-", "y+"]

[stirrer]
size = [0.5, 1]
start = [-0.5, -2]
stroke = 1
period = 7.5

[particles]
count = 123
radius_min = 0.011
radius_max = 0.033
distribution = "uniform_volume"
seed = 98765

[material]
density = 2500
youngs_modulus = 7e7
poisson_ratio = -0.3
shear_modulus = 2.5e7
damping_normal = 12.5
damping_tangential = 0
friction = 0

[wall_material]
youngs_modulus = 2e8
poisson_ratio = 0.1
shear_modulus = 9e7
damping_normal = 1
damping_tangential = 2
friction = 0.9

[contact]
normal = "hertz"

[integrator]
scheme = "gear6"
skin = 0.0025

[time]
dt = 2e-6
dt_safety = 0.2
duration = 12.5
settle = 0.75

[physics]
gravity = [0.5, 0, -9.81]

[output]
file = "out/run one.h5"
snapshot_interval = 0.5
timeseries_interval = 0.001
checkpoint_interval = 3

[analysis]
rv = 0.05
window = [1.5, 9]
)";

TEST(SceneParse, EveryKeyIsRead) {
  const Scene s = parse_scene(kFullScene, {}, "full");
  EXPECT_EQ(s.domain.min, (std::array<double, 3>{-1, -2.5, 0.125}));
  EXPECT_EQ(s.domain.max, (std::array<double, 3>{3, 4, 5.5}));
  EXPECT_EQ(s.domain.walls, (std::array<bool, 6>{true, false, false, true, false, true}));
  ASSERT_TRUE(s.stirrer.has_value());
  EXPECT_EQ(s.stirrer->size, (std::array<double, 2>{0.5, 1}));
  EXPECT_EQ(s.stirrer->start, (std::array<double, 2>{-0.5, -2}));
  EXPECT_EQ(s.stirrer->stroke, 1.0);
  EXPECT_EQ(s.stirrer->period, 7.5);
  EXPECT_EQ(s.particles.count, 123);
  EXPECT_EQ(s.particles.radius_min, 0.011);
  EXPECT_EQ(s.particles.radius_max, 0.033);
  EXPECT_EQ(s.particles.distribution, Distribution::uniform_volume);
  EXPECT_EQ(s.particles.seed, 98765u);
  EXPECT_TRUE(s.particles.file.empty());
  EXPECT_EQ(s.material.density, 2500.0);
  EXPECT_EQ(s.material.youngs_modulus, 7e7);
  EXPECT_EQ(s.material.poisson_ratio, -0.3);
  EXPECT_EQ(s.material.shear_modulus, 2.5e7);
  EXPECT_EQ(s.material.damping_normal, 12.5);
  EXPECT_EQ(s.material.damping_tangential, 0.0);
  EXPECT_EQ(s.material.friction, 0.0);
  EXPECT_EQ(s.wall_material.youngs_modulus, 2e8);
  EXPECT_EQ(s.wall_material.poisson_ratio, 0.1);
  EXPECT_EQ(s.wall_material.shear_modulus, 9e7);
  EXPECT_EQ(s.wall_material.damping_normal, 1.0);
  EXPECT_EQ(s.wall_material.damping_tangential, 2.0);
  EXPECT_EQ(s.wall_material.friction, 0.9);
  EXPECT_EQ(s.contact_normal, NormalLaw::hertz);
  EXPECT_EQ(s.integrator.scheme, IntegratorScheme::gear6);
  EXPECT_EQ(s.integrator.skin, 0.0025);
  EXPECT_FALSE(s.time.dt_auto);
  EXPECT_EQ(s.time.dt, 2e-6);
  EXPECT_EQ(s.time.dt_safety, 0.2);
  EXPECT_EQ(s.time.duration, 12.5);
  EXPECT_EQ(s.time.settle, 0.75);
  EXPECT_EQ(s.gravity, (std::array<double, 3>{0.5, 0, -9.81}));
  EXPECT_EQ(s.output.file, "out/run one.h5");
  EXPECT_EQ(s.output.snapshot_interval, 0.5);
  EXPECT_EQ(s.output.timeseries_interval, 0.001);
  EXPECT_EQ(s.output.checkpoint_interval, 3.0);
  EXPECT_EQ(s.analysis.rv, 0.05);
  EXPECT_EQ(s.analysis.window, (std::array<double, 2>{1.5, 9}));
}

TEST(SceneParse, DefaultsOfTheMinimalScene) {
  const Scene s = parse_scene(kMinimalScene, {}, "minimal");
  EXPECT_EQ(s.domain.walls, (std::array<bool, 6>{true, true, true, false, true, true}));
  EXPECT_FALSE(s.stirrer.has_value());
  EXPECT_EQ(s.particles.distribution, Distribution::uniform);
  EXPECT_EQ(s.particles.seed, 1u);
  // wall_material: each key from material.
  EXPECT_EQ(s.wall_material.youngs_modulus, 1e6);
  EXPECT_EQ(s.wall_material.poisson_ratio, 0.25);
  EXPECT_EQ(s.wall_material.shear_modulus, 4e5);
  EXPECT_EQ(s.wall_material.damping_normal, 10.0);
  EXPECT_EQ(s.wall_material.damping_tangential, 20.0);
  EXPECT_EQ(s.wall_material.friction, 0.3);
  EXPECT_EQ(s.contact_normal, NormalLaw::hooke);
  EXPECT_EQ(s.integrator.scheme, IntegratorScheme::gear6);
  EXPECT_EQ(s.integrator.skin, 1e-3);
  EXPECT_TRUE(s.time.dt_auto);
  EXPECT_EQ(s.time.dt_safety, 1.0 / 15.0);
  EXPECT_EQ(s.time.duration, 1.0);
  EXPECT_EQ(s.time.settle, 0.0);
  EXPECT_EQ(s.gravity, (std::array<double, 3>{0, -10, 0}));
  EXPECT_EQ(s.output.file, "granmix.h5");
  EXPECT_EQ(s.output.snapshot_interval, 1.0);
  EXPECT_EQ(s.output.timeseries_interval, 0.01);
  EXPECT_EQ(s.output.checkpoint_interval, 10.0);
  EXPECT_EQ(s.analysis.rv, 0.03);
  EXPECT_EQ(s.analysis.window, (std::array<double, 2>{0, 1.0}));
}

TEST(SceneParse, PartialWallMaterialTakesTheRestFromMaterial) {
  const Scene s = parse_scene(std::string(kMinimalScene) + "[wall_material]\nfriction = 0.8\n");
  EXPECT_EQ(s.wall_material.friction, 0.8);
  EXPECT_EQ(s.material.friction, 0.3);
  EXPECT_EQ(s.wall_material.youngs_modulus, 1e6);
}

TEST(SceneParse, EmptyWallListMeansNoWalls) {
  const Scene s = parse_scene(kMinimalScene, {"domain.walls=[]"});
  EXPECT_EQ(s.domain.walls, (std::array<bool, 6>{}));
}

TEST(SceneParse, DefaultWindowFollowsTheOverriddenDuration) {
  const Scene s = parse_scene(kMinimalScene, {"time.duration=5"});
  EXPECT_EQ(s.analysis.window, (std::array<double, 2>{0, 5}));
}

TEST(SceneOverrides, ValuesAreTomlOrBareWords) {
  const Scene s =
      parse_scene(kMinimalScene, {"time.duration=5", "domain.walls=[\"x-\",\"y-\"]", "time.dt=\"auto\"",
                                  "contact.normal=hertz", " material.friction = 0.75 ", "time.dt_safety=1"});
  EXPECT_EQ(s.time.duration, 5.0);
  EXPECT_EQ(s.domain.walls, (std::array<bool, 6>{true, false, true, false, false, false}));
  EXPECT_TRUE(s.time.dt_auto);
  EXPECT_EQ(s.contact_normal, NormalLaw::hertz);
  EXPECT_EQ(s.material.friction, 0.75);
  EXPECT_EQ(s.time.dt_safety, 1.0);
  EXPECT_TRUE(parse_scene(kMinimalScene, {"time.dt=1e-5", "time.dt=auto"}).time.dt_auto) << "the last one wins";
  EXPECT_EQ(parse_scene(kMinimalScene, {"output.file=run.h5"}).output.file, "run.h5");
}

TEST(SceneOverrides, CanAddATable) {
  const Scene s = parse_scene(
      kMinimalScene, {"stirrer.size=[0.1,0.1]", "stirrer.start=[0,0]", "stirrer.stroke=0.5", "stirrer.period=2"});
  ASSERT_TRUE(s.stirrer.has_value());
  EXPECT_EQ(s.stirrer->stroke, 0.5);
  // A partial new table is still checked for its required keys.
  expect_input_error([] { parse_scene(kMinimalScene, {"stirrer.size=[0.1,0.1]"}); }, "stirrer.start");
}

TEST(SceneOverrides, SwitchingTheBedSource) {
  // A file override drops the base's generator keys, and the other way round.
  const Scene f = parse_scene(kMinimalScene, {"particles.file=bed.csv"});
  EXPECT_EQ(f.particles.file, "bed.csv");
  EXPECT_EQ(f.particles.count, 0);
  const Scene base = parse_scene(kMinimalScene, {"particles.file=bed.csv"});
  const std::string text = to_toml(base);
  const Scene g = parse_scene(text, {"particles.count=5", "particles.radius_min=0.01", "particles.radius_max=0.01"});
  EXPECT_TRUE(g.particles.file.empty());
  EXPECT_EQ(g.particles.count, 5);
  // Both in the text: a conflict.
  std::string both = kMinimalScene;
  both.insert(both.find("[particles]\n") + 12, "file = 'x.csv'\n");
  expect_input_error([&] { parse_scene(both); }, "particles.count");
}

TEST(SceneOverrides, MalformedOverrides) {
  for (const char* o : {"time.duration", "duration=5", "time.duration.x=5", "=5", ".x=1", "time.=1"}) {
    try {
      parse_scene(kMinimalScene, {o});
      ADD_FAILURE() << o << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(o), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("table.key=value"), std::string::npos) << e.what();
    }
  }
  // One value only: no smuggled extra keys.
  expect_input_error([] { parse_scene(kMinimalScene, {"time.duration=5\nsettle = 1"}); }, "time.duration");
  // An override of a table that is a plain value in the text.
  expect_input_error([] { parse_scene("time = 3\n" + std::string(kMinimalScene), {"time.duration=5"}); }, "time");
}

TEST(SceneOverrides, ErrorsSayTheyCameFromTheOverride) {
  const std::string msg =
      expect_input_error([] { parse_scene(kMinimalScene, {"material.friction=-0.2"}, "x.toml"); }, "material.friction");
  EXPECT_NE(msg.find("material.friction = -0.2: must be >= 0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("override 'material.friction=-0.2'"), std::string::npos) << msg;
  const std::string in_file = expect_input_error(
      [] { parse_scene(std::string(kMinimalScene) + "[contact]\nnormal = 'hurtz'\n", {}, "x.toml"); },
      "contact.normal");
  EXPECT_NE(in_file.find("(in x.toml)"), std::string::npos) << in_file;
  EXPECT_NE(in_file.find("did you mean 'hertz'"), std::string::npos) << in_file;
  const std::string table = expect_input_error([] { parse_scene(kMinimalScene, {"foo.bar=1"}); }, "foo");
  EXPECT_NE(table.find("override 'foo.bar=1'"), std::string::npos) << table;
}

TEST(SceneSyntax, TomlErrorsCarryLineAndColumn) {
  try {
    parse_scene("[domain]\nmin = [0, 0,\n", {}, "broken.toml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("scene error: broken.toml:", 0), 0u) << msg;
    EXPECT_NE(msg.find("invalid TOML"), std::string::npos) << msg;
    EXPECT_NE(msg.find("broken.toml:2:"), std::string::npos) << msg;  // the unterminated array
  }
  try {
    parse_scene("[domain]\nmin = [0, 0, 0]\nmin = [1, 1, 1]\n", {}, "dup.toml");
    FAIL() << "accepted a duplicate key";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("dup.toml:3:"), std::string::npos) << e.what();
  }
}

TEST(SceneRoundTrip, PaperScene) {
  const Scene s = default_scene();
  const std::string text = to_toml(s);
  const Scene back = parse_scene(text, {}, "round trip");
  EXPECT_TRUE(back == s) << text;
  EXPECT_EQ(to_toml(back), text);
}

TEST(SceneRoundTrip, FullSceneAndAwkwardDoubles) {
  const Scene s =
      parse_scene(kFullScene, {"material.density=2500.0000000000005", "physics.gravity=[0.1, 0.2, 0.30000000000000004]",
                               "analysis.rv=0.1e-2", "integrator.skin=3.3333333333333335e-4"});
  EXPECT_EQ(s.material.density, 2500.0000000000005);
  const Scene back = parse_scene(to_toml(s), {}, "round trip");
  EXPECT_TRUE(back == s) << to_toml(s);
  EXPECT_EQ(back.gravity[2], 0.30000000000000004);
}

TEST(SceneRoundTrip, FileBedNoBarAutoDt) {
  const Scene s =
      parse_scene(kMinimalScene, {"particles.file=beds/a \"quoted\" name.csv", "time.dt=auto", "domain.walls=[]"});
  const Scene back = parse_scene(to_toml(s));
  EXPECT_TRUE(back == s) << to_toml(s);
  EXPECT_EQ(back.particles.file, "beds/a \"quoted\" name.csv");
}

// "table.key" -> the value text of its line, from a resolved scene's text.
std::map<std::string, std::string> written_keys(const std::string& toml) {
  std::map<std::string, std::string> keys;
  std::istringstream in(toml);
  std::string line, table;
  while (std::getline(in, line)) {
    if (line.size() > 2 && line.front() == '[') table = line.substr(1, line.size() - 2);
    const auto eq = line.find(" = ");
    if (eq != std::string::npos && line.front() != '#') keys[table + "." + line.substr(0, eq)] = line.substr(eq + 3);
  }
  return keys;
}

TEST(SceneRoundTrip, EqualityAndTheWriterNoticeEveryKey) {
  // The comparison is what the round trip tests rely on, and the writer is what a run stores:
  // a change of any key must make the scenes differ and change that key's line. One valid
  // change per key of the format (a key added without one here fails the first check).
  const std::map<std::string, std::string> change = {{"domain.min", "[-0.01,0,0]"},
                                                     {"domain.max", "[0.2,0.4,0.3]"},
                                                     {"domain.walls", "[\"x-\"]"},
                                                     {"stirrer.size", "[0.04,0.06]"},
                                                     {"stirrer.start", "[0.031,0]"},
                                                     {"stirrer.stroke", "0.09"},
                                                     {"stirrer.period", "21"},
                                                     {"stirrer.max_force", "300"},
                                                     {"particles.count", "1500"},
                                                     {"particles.radius_min", "0.006"},
                                                     {"particles.radius_max", "0.014"},
                                                     {"particles.distribution", "uniform_volume"},
                                                     {"particles.seed", "2"},
                                                     {"particles.file", "bed.csv"},
                                                     {"material.density", "800"},
                                                     {"material.youngs_modulus", "2e7"},
                                                     {"material.poisson_ratio", "0.3"},
                                                     {"material.shear_modulus", "3.1e6"},
                                                     {"material.damping_normal", "90"},
                                                     {"material.damping_tangential", "90"},
                                                     {"material.friction", "0.4"},
                                                     {"wall_material.youngs_modulus", "2e7"},
                                                     {"wall_material.poisson_ratio", "0.3"},
                                                     {"wall_material.shear_modulus", "3.1e6"},
                                                     {"wall_material.damping_normal", "90"},
                                                     {"wall_material.damping_tangential", "90"},
                                                     {"wall_material.friction", "0.6"},
                                                     {"contact.normal", "hertz"},
                                                     {"contact.tangential_start", "touch"},
                                                     {"integrator.scheme", "verlet"},
                                                     {"integrator.skin", "0.002"},
                                                     {"time.dt", "auto"},
                                                     {"time.dt_safety", "0.1"},
                                                     {"time.dt_check", "warn"},
                                                     {"time.duration", "30"},
                                                     {"time.settle", "1"},
                                                     {"time.resettle", "0.25"},
                                                     {"physics.gravity", "[0,-9.81,0]"},
                                                     {"output.file", "x.h5"},
                                                     {"output.snapshot_interval", "2"},
                                                     {"output.timeseries_interval", "0.02"},
                                                     {"output.checkpoint_interval", "5"},
                                                     {"analysis.rv", "0.02"},
                                                     {"analysis.window", "[0,50]"},
                                                     {"analysis.exclude_stroke_ends", "0.5"},
                                                     {"analysis.pi_mean_window", "[1,50]"},
                                                     {"analysis.mixing_classes", "y_classes"},
                                                     {"analysis.lacey", "false"},
                                                     {"analysis.lacey_cell", "3"},
                                                     {"analysis.lacey_fraction", "count"},
                                                     {"analysis.lacey_min_count", "10"},
                                                     {"analysis.nearest_neighbour", "false"},
                                                     {"analysis.neighbours", "6"},
                                                     {"analysis.doucet", "false"},
                                                     {"guard.max_overlap", "0.4"},
                                                     {"guard.max_speed", "0"},
                                                     {"guard.energy_jump", "0"},
                                                     {"ensemble.velocity_perturbation", "1e-9"},
                                                     {"ensemble.member", "3"}};
  const Scene base = default_scene();
  const auto base_lines = written_keys(to_toml(base));
  std::size_t keys = 0;
  for (const auto& [table, names] : scene_keys()) {
    for (const std::string& name : names) {
      const std::string key = table + "." + name;
      ++keys;
      const auto it = change.find(key);
      ASSERT_NE(it, change.end()) << key << ": no change for this key in the test";
      const Scene changed = default_scene({key + "=" + it->second});
      EXPECT_FALSE(changed == base) << key;
      const auto lines = written_keys(to_toml(changed));
      ASSERT_TRUE(lines.count(key)) << key << " not written:\n" << to_toml(changed);
      EXPECT_TRUE(!base_lines.count(key) || base_lines.at(key) != lines.at(key)) << key << " = " << lines.at(key);
    }
  }
  EXPECT_EQ(keys, change.size()) << "a change for a key the format does not have";
  Scene no_bar = base;
  no_bar.stirrer.reset();
  EXPECT_FALSE(no_bar == base);
  EXPECT_EQ(written_keys(to_toml(no_bar)).count("stirrer.size"), 0u);
}

TEST(SceneRoundTrip, GuardAndTimeStepCheck) {
  // Defaults: max_overlap 2, max_speed "auto", energy_jump 1000, dt_check "refuse".
  const Scene d = default_scene();
  EXPECT_EQ(d.guard.max_overlap, 2.0);
  EXPECT_TRUE(d.guard.max_speed_auto);
  EXPECT_EQ(d.guard.energy_jump, 1000.0);
  EXPECT_EQ(d.time.dt_check, DtCheck::refuse);
  EXPECT_NE(to_toml(d).find("\n[guard]\nmax_overlap = 2.0\nmax_speed = \"auto\"\nenergy_jump = 1000.0\n"),
            std::string::npos)
      << to_toml(d);
  const Scene s =
      default_scene({"guard.max_overlap=0.25", "guard.max_speed=12.5", "guard.energy_jump=0", "time.dt_check=off"});
  EXPECT_EQ(s.guard.max_overlap, 0.25);
  EXPECT_FALSE(s.guard.max_speed_auto);
  EXPECT_EQ(s.guard.max_speed, 12.5);
  EXPECT_EQ(s.guard.energy_jump, 0.0);
  EXPECT_EQ(s.time.dt_check, DtCheck::off);
  const Scene back = parse_scene(to_toml(s), {}, "round trip");
  EXPECT_TRUE(back == s) << to_toml(s);
  EXPECT_TRUE(default_scene({"guard.max_speed=12.5", "guard.max_speed=auto"}).guard.max_speed_auto);
}

TEST(SceneRoundTrip, Ensemble) {
  const Scene d = default_scene();
  EXPECT_EQ(d.ensemble.velocity_perturbation, 0.0);
  EXPECT_EQ(d.ensemble.member, 0u);
  EXPECT_NE(to_toml(d).find("\n[ensemble]\nvelocity_perturbation = 0.0\nmember = 0\n"), std::string::npos)
      << to_toml(d);
  const Scene s = default_scene({"ensemble.velocity_perturbation=1e-9", "ensemble.member=12"});
  EXPECT_EQ(s.ensemble.velocity_perturbation, 1e-9);
  EXPECT_EQ(s.ensemble.member, 12u);
  const Scene back = parse_scene(to_toml(s), {}, "round trip");
  EXPECT_TRUE(back == s) << to_toml(s);
}

TEST(SceneBuiltin, DefaultSceneIsPaperToml) {
  const std::string path = scenes_dir() + "/paper.toml";
  EXPECT_EQ(std::string(paper_scene_text()), read_text(path)) << "the embedded text is stale";
  EXPECT_TRUE(default_scene() == load_scene_file(path));
}

TEST(SceneBuiltin, PaperValues) {
  // Table 1 and the defaults for what the paper leaves open (apps/scenes/README.md).
  const Scene s = default_scene();
  EXPECT_EQ(s.domain.max, (std::array<double, 3>{0.2, 0.4, 0.2}));
  EXPECT_EQ(s.domain.walls, (std::array<bool, 6>{true, true, true, false, true, true}));
  ASSERT_TRUE(s.stirrer.has_value());
  EXPECT_EQ(s.stirrer->size, (std::array<double, 2>{0.04, 0.05}));
  EXPECT_EQ(s.stirrer->start, (std::array<double, 2>{0.03, 0.0}));
  EXPECT_EQ(s.stirrer->stroke, 0.1);
  EXPECT_EQ(s.stirrer->period, 20.0);
  EXPECT_EQ(s.particles.count, 1600);
  EXPECT_EQ(s.material.density, 700.0);
  EXPECT_EQ(s.material.shear_modulus, 3e6);
  EXPECT_EQ(s.material.friction, 0.5);
  EXPECT_EQ(s.time.dt, 1e-5);
  EXPECT_FALSE(s.time.dt_auto);
  EXPECT_EQ(s.time.duration, 40.0);
  EXPECT_EQ(s.time.settle, 2.0);
  EXPECT_EQ(s.output.file, "paper.h5");
  EXPECT_EQ(s.analysis.window, (std::array<double, 2>{0, 100}));
}

TEST(SceneFiles, ShippedScenesLoad) {
  const Scene impact = load_scene_file(scenes_dir() + "/impact.toml");
  EXPECT_EQ(impact.particles.file, scenes_dir() + "/impact.csv") << "relative to the scene file";
  EXPECT_EQ(impact.domain.walls, (std::array<bool, 6>{}));
  EXPECT_FALSE(impact.stirrer.has_value());
  const Scene pour = load_scene_file(scenes_dir() + "/pour.toml");
  EXPECT_FALSE(pour.stirrer.has_value());
  EXPECT_EQ(pour.particles.count, 300);
  // A file named by an override is taken as given (relative to the working directory).
  EXPECT_EQ(load_scene_file(scenes_dir() + "/impact.toml", {"particles.file=other.csv"}).particles.file, "other.csv");
}

TEST(SceneFiles, UnreadableFile) {
  try {
    load_scene_file(scenes_dir() + "/no-such-scene.toml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-scene.toml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace granmix::test

namespace granmix::test {
namespace {

// apps/scenes/README.md documents every key the parser accepts, and no other: each section
// "### `[table]`" has a key table (header "| key | ...") with a row "| `key` | ..." per key
// ([wall_material] says "the keys of `[material]` except `density`" instead), and the tables
// and keys are those of scene_keys().
TEST(SceneDocs, TheKeyTablesAreTheParsersKeys) {
  std::ifstream in(std::string(GRANMIX_SCENES_DIR) + "/README.md");
  ASSERT_TRUE(in) << GRANMIX_SCENES_DIR << "/README.md";
  std::map<std::string, std::set<std::string>> documented;
  std::string line, table;
  bool in_keys = false, in_key_table = false;  // a key table's header row starts "| key |"
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) in_keys = line == "## Keys";
    if (!in_keys) continue;
    if (line.rfind("| key |", 0) == 0) in_key_table = true;
    if (line.empty()) in_key_table = false;
    if (line.rfind("### `[", 0) == 0) {
      table = line.substr(6, line.find("]`") - 6);
      documented[table];
    } else if (!table.empty() && in_key_table && line.rfind("| `", 0) == 0) {
      documented[table].insert(line.substr(3, line.find('`', 3) - 3));
    } else if (!table.empty() && line.find("The keys of `[material]` except `density`") != std::string::npos) {
      documented[table].insert("(material except density)");
    }
  }
  std::map<std::string, std::set<std::string>> parsed;
  for (const auto& [t, keys] : scene_keys()) parsed[t] = std::set<std::string>(keys.begin(), keys.end());
  ASSERT_TRUE(documented.count("wall_material"));
  if (documented["wall_material"] == std::set<std::string>{"(material except density)"}) {
    documented["wall_material"] = documented["material"];
    documented["wall_material"].erase("density");
  }
  for (const auto& [t, keys] : parsed) {
    ASSERT_TRUE(documented.count(t)) << "[" << t << "] has no section in apps/scenes/README.md";
    for (const std::string& k : keys) EXPECT_TRUE(documented[t].count(k)) << t << "." << k << " is not documented";
  }
  for (const auto& [t, keys] : documented) {
    ASSERT_TRUE(parsed.count(t)) << "apps/scenes/README.md documents [" << t << "], which the parser does not know";
    for (const std::string& k : keys)
      EXPECT_TRUE(parsed[t].count(k)) << t << "." << k << " is documented but not parsed";
  }
}

}  // namespace
}  // namespace granmix::test
