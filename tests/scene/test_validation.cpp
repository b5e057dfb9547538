// Bad scenes: every key with at least one bad value, unknown names, wrong types, missing keys.
#include "scene_test_util.hpp"

#include <algorithm>
#include <utility>
#include <vector>

namespace granmix::test {
namespace {

struct BadCase {
  const char* override_text;
  const char* key;  // the key the error must name
};

// Applied to the paper scene one at a time; each must fail naming the key.
const std::vector<BadCase> kBadValues = {
    {"domain.min=[0,0]", "domain.min"},
    {"domain.min=[0,0,\"a\"]", "domain.min"},
    {"domain.min=1", "domain.min"},
    {"domain.min=[0,0,nan]", "domain.min"},
    {"domain.max=[0.2,0,0.2]", "domain.max"},
    {"domain.max=[0.2,0.4,-1]", "domain.max"},
    {"domain.max=[0.2,0.4,inf]", "domain.max"},
    {"domain.walls=[\"x-\",\"x-\"]", "domain.walls"},
    {"domain.walls=[\"w+\"]", "domain.walls"},
    {"domain.walls=\"x-\"", "domain.walls"},
    {"domain.walls=[1]", "domain.walls"},
    {"stirrer.size=[0,0.05]", "stirrer.size"},
    {"stirrer.size=[0.04]", "stirrer.size"},
    {"stirrer.size=[0.04,0.5]", "stirrer.size"},
    {"stirrer.size=[0.3,0.05]", "stirrer.size"},
    {"stirrer.start=[-0.01,0]", "stirrer.start"},
    {"stirrer.start=[0.03,-0.01]", "stirrer.start"},
    {"stirrer.start=[0.3,0]", "stirrer.start"},
    {"stirrer.start=0.03", "stirrer.start"},
    {"stirrer.stroke=-0.1", "stirrer.stroke"},
    {"stirrer.stroke=0.2", "stirrer.stroke"},
    {"stirrer.stroke=\"far\"", "stirrer.stroke"},
    {"stirrer.period=0", "stirrer.period"},
    {"stirrer.period=-20", "stirrer.period"},
    {"particles.count=0", "particles.count"},
    {"particles.count=-5", "particles.count"},
    {"particles.count=20000000", "particles.count"},
    {"particles.count=1600.0", "particles.count"},
    {"particles.count=many", "particles.count"},
    {"particles.radius_min=0", "particles.radius_min"},
    {"particles.radius_min=-0.005", "particles.radius_min"},
    {"particles.radius_max=0.001", "particles.radius_max"},
    {"particles.radius_max=0.15", "particles.radius_max"},
    {"particles.radius_max=[0.015]", "particles.radius_max"},
    {"particles.distribution=gauss", "particles.distribution"},
    {"particles.distribution=1", "particles.distribution"},
    {"particles.seed=-1", "particles.seed"},
    {"particles.seed=1.0", "particles.seed"},
    {"particles.file=\"\"", "particles.file"},
    {"particles.file=3", "particles.file"},
    {"material.density=0", "material.density"},
    {"material.density=-700", "material.density"},
    {"material.density=inf", "material.density"},
    {"material.youngs_modulus=0", "material.youngs_modulus"},
    {"material.poisson_ratio=0.5", "material.poisson_ratio"},
    {"material.poisson_ratio=-1", "material.poisson_ratio"},
    {"material.poisson_ratio=0.7", "material.poisson_ratio"},
    {"material.shear_modulus=-3e6", "material.shear_modulus"},
    {"material.damping_normal=-1", "material.damping_normal"},
    {"material.damping_tangential=-100", "material.damping_tangential"},
    {"material.friction=-0.2", "material.friction"},
    {"material.friction=high", "material.friction"},
    {"wall_material.youngs_modulus=-1e7", "wall_material.youngs_modulus"},
    {"wall_material.poisson_ratio=0.5", "wall_material.poisson_ratio"},
    {"wall_material.shear_modulus=0", "wall_material.shear_modulus"},
    {"wall_material.damping_normal=-1", "wall_material.damping_normal"},
    {"wall_material.damping_tangential=-1", "wall_material.damping_tangential"},
    {"wall_material.friction=-0.1", "wall_material.friction"},
    {"wall_material.density=700", "wall_material.density"},
    {"contact.normal=hurtz", "contact.normal"},
    {"contact.normal=1", "contact.normal"},
    {"contact.tangential_start=touching", "contact.tangential_start"},
    {"contact.tangential_start=0", "contact.tangential_start"},
    {"integrator.scheme=leapfrog", "integrator.scheme"},
    {"integrator.skin=-0.001", "integrator.skin"},
    {"integrator.skin=1.0", "integrator.skin"},
    {"time.dt=0", "time.dt"},
    {"time.dt=-1e-5", "time.dt"},
    {"time.dt=fast", "time.dt"},
    {"time.dt=[1e-5]", "time.dt"},
    {"time.dt_safety=0", "time.dt_safety"},
    {"time.dt_check=never", "time.dt_check"},
    {"guard.max_overlap=0", "guard.max_overlap"},
    {"guard.max_overlap=2.5", "guard.max_overlap"},
    {"guard.max_speed=-1", "guard.max_speed"},
    {"guard.max_speed=fast", "guard.max_speed"},
    {"guard.energy_jump=1", "guard.energy_jump"},
    {"guard.energy_jump=-2", "guard.energy_jump"},
    {"guard.max_ovrelap=0.5", "guard.max_ovrelap"},
    {"ensemble.velocity_perturbation=-1e-9", "ensemble.velocity_perturbation"},
    {"ensemble.velocity_perturbation=0.002", "ensemble.velocity_perturbation"},
    {"ensemble.velocity_perturbation=nan", "ensemble.velocity_perturbation"},
    {"ensemble.member=-1", "ensemble.member"},
    {"ensemble.member=1.5", "ensemble.member"},
    {"ensemble.members=8", "ensemble.members"},
    {"time.dt_safety=1.5", "time.dt_safety"},
    {"time.duration=-1", "time.duration"},
    {"time.duration=5s", "time.duration"},
    {"time.settle=-1", "time.settle"},
    {"physics.gravity=[0,-10]", "physics.gravity"},
    {"physics.gravity=[0,\"a\",0]", "physics.gravity"},
    {"output.file=\"\"", "output.file"},
    {"output.file=3", "output.file"},
    {"output.snapshot_interval=0", "output.snapshot_interval"},
    {"output.timeseries_interval=-0.01", "output.timeseries_interval"},
    {"output.timeseries_interval=1e-6", "output.timeseries_interval"},
    {"output.checkpoint_interval=0", "output.checkpoint_interval"},
    {"analysis.rv=0", "analysis.rv"},
    {"analysis.window=[10,5]", "analysis.window"},
    {"analysis.window=[5,5]", "analysis.window"},
    {"analysis.window=[-1,5]", "analysis.window"},
    {"analysis.window=[0]", "analysis.window"},
    // unknown keys and tables, by override
    {"material.frction=0.5", "material.frction"},
    {"time.step=1e-5", "time.step"},
    {"foo.bar=1", "foo"},
};

TEST(SceneValidation, EveryKeyRejectsBadValues) {
  for (const BadCase& c : kBadValues) {
    SCOPED_TRACE(c.override_text);
    expect_input_error([&] { default_scene({c.override_text}); }, c.key);
  }
}

TEST(SceneValidation, BadValuesAreTheOnlyProblem) {
  // Guards the table above: the paper scene itself is valid, so each failure is the override's.
  EXPECT_NO_THROW(default_scene());
}

TEST(SceneValidation, MessageNamesKeyValueAndRule) {
  const std::string msg = expect_input_error([] { default_scene({"material.friction=-0.2"}); }, "material.friction");
  EXPECT_NE(msg.find("scene error: material.friction = -0.2: must be >= 0"), std::string::npos) << msg;
  const std::string walls = expect_input_error([] { default_scene({"domain.walls=[\"x-\",\"q\"]"}); }, "domain.walls");
  EXPECT_NE(walls.find("\"q\""), std::string::npos) << walls;
  EXPECT_NE(walls.find("x-, x+, y-, y+, z-, z+"), std::string::npos) << walls;
}

TEST(SceneValidation, FlushBarIsLegal) {
  // The hard case (apps/scenes/README.md, "[stirrer]"): flush with the left wall, and flush with
  // the right one at the end of the stroke.
  EXPECT_NO_THROW(default_scene({"stirrer.start=[0.0,0.0]"}));
  EXPECT_NO_THROW(default_scene({"stirrer.start=[0.06,0.0]"}));
  EXPECT_NO_THROW(default_scene({"stirrer.stroke=0"}));
}

TEST(SceneValidation, UnknownTablesAndKeysInTheText) {
  const std::string base = kMinimalScene;
  expect_input_error([&] { parse_scene(base + "[materials]\ndensity = 1\n"); }, "materials");
  expect_input_error([&] { parse_scene(base + "[[domain2]]\nx = 1\n"); }, "domain2");
  expect_input_error([&] { parse_scene("seed = 3\n" + base); }, "seed");
  expect_input_error([&] { parse_scene(base + "[time]\ndurration = 3\n"); }, "time.durration");
  expect_input_error([&] { parse_scene(base + "[time.extra]\nx = 3\n"); }, "time.extra");
  const std::string typo = expect_input_error([&] { parse_scene(base + "[output]\nsnapshot_intervall = 1\n"); },
                                              "output.snapshot_intervall");
  EXPECT_NE(typo.find("did you mean 'snapshot_interval'"), std::string::npos) << typo;
  // A typo is reported as such even when it also leaves a required key missing.
  std::string text = base;
  text.replace(text.find("density"), 7, "desnity");
  expect_input_error([&] { parse_scene(text); }, "material.desnity");
}

TEST(SceneValidation, WrongTypesInTheText) {
  const std::string base = kMinimalScene;
  expect_input_error([&] { parse_scene(base + "[physics]\ngravity = 10\n"); }, "physics.gravity");
  expect_input_error([&] { parse_scene(base + "[contact]\nnormal = true\n"); }, "contact.normal");
  expect_input_error([&] { parse_scene(base + "[time]\nduration = 1979-05-27\n"); }, "time.duration");
  expect_input_error([&] { parse_scene("contact = 'hooke'\n" + base); }, "contact");
  expect_input_error([&] { parse_scene(base + "[analysis]\nwindow = {t1 = 0, t2 = 1}\n"); }, "analysis.window");
}

TEST(SceneValidation, MissingRequiredKeys) {
  const std::string base = kMinimalScene;
  const std::vector<std::pair<std::string, std::string>> lines = {
      {"min = [0, 0, 0]", "domain.min"},
      {"max = [1, 2, 3]", "domain.max"},
      {"count = 10", "particles.count"},
      {"radius_min = 0.01", "particles.radius_min"},
      {"radius_max = 0.02", "particles.radius_max"},
      {"density = 1000", "material.density"},
      {"youngs_modulus = 1e6", "material.youngs_modulus"},
      {"poisson_ratio = 0.25", "material.poisson_ratio"},
      {"shear_modulus = 4e5", "material.shear_modulus"},
      {"damping_normal = 10", "material.damping_normal"},
      {"damping_tangential = 20", "material.damping_tangential"},
      {"friction = 0.3", "material.friction"},
  };
  for (const auto& [line, key] : lines) {
    std::string text = base;
    text.erase(text.find(line), line.size());
    const std::string msg = expect_input_error([&] { parse_scene(text); }, key);
    EXPECT_NE(msg.find("missing"), std::string::npos) << msg;
  }
  for (const std::string table : {"domain", "particles", "material"}) {
    // Drop the whole table, header and keys.
    std::string text = base;
    const auto start = text.find("[" + table + "]");
    const auto end = text.find("\n[", start);  // the next table header
    text.erase(start, end == std::string::npos ? std::string::npos : end + 1 - start);
    expect_input_error([&] { parse_scene(text); }, table);
  }
  // A present [stirrer] needs all four keys.
  for (const char* k : {"size", "start", "stroke", "period"}) {
    std::vector<std::string> o = {"stirrer.size=[0.1,0.1]", "stirrer.start=[0,0]", "stirrer.stroke=0.5",
                                  "stirrer.period=2"};
    o.erase(std::find_if(o.begin(), o.end(), [&](const std::string& s) { return s.find(k) != std::string::npos; }));
    expect_input_error([&] { parse_scene(base, o); }, std::string("stirrer.") + k);
  }
}

// Several faults: the first found is the message (apps/scenes/README.md, "Rules"): the tables in
// the format's order, in each its values (type and form) before its ranges; a bar's corner outside the
// domain is the corner's fault, not the size's or the stroke's that reach beyond it from there.
TEST(SceneValidation, OfSeveralFaultsTheFirstInTheFormatsOrder) {
  expect_input_error([] { default_scene({"time.dt=-1", "time.duration=\"x\""}); }, "time.duration");
  expect_input_error([] { default_scene({"time.duration=-1", "time.dt=-1"}); }, "time.dt");
  expect_input_error([] { default_scene({"guard.max_overlap=0", "analysis.rv=0"}); }, "analysis.rv");
  expect_input_error([] { default_scene({"particles.count=0", "particles.seed=-1"}); }, "particles.seed");
  expect_input_error([] { default_scene({"stirrer.size=[0.5,0.05]", "stirrer.start=[0.3,0]"}); }, "stirrer.start");
  expect_input_error([] { default_scene({"stirrer.stroke=0.5", "stirrer.start=[0.3,0]"}); }, "stirrer.start");
  expect_input_error([] { default_scene({"stirrer.stroke=0.5", "stirrer.size=[0.3,0.05]"}); }, "stirrer.size");
}

TEST(SceneValidation, TheMixingIndicesKeys) {
  const Scene d = default_scene();
  EXPECT_TRUE(d.analysis.lacey && d.analysis.nearest_neighbour && d.analysis.doucet);  // on in every run
  EXPECT_EQ(d.analysis.mixing_classes, MixingClasses::median);
  EXPECT_EQ(d.analysis.lacey_fraction, LaceyBasis::volume);
  EXPECT_EQ(d.analysis.lacey_cell, 2.0);
  EXPECT_EQ(d.analysis.lacey_min_count, 5);
  EXPECT_EQ(d.analysis.neighbours, 12);
  EXPECT_EQ(default_scene({"analysis.lacey_cell=0.5", "analysis.neighbours=100"}).analysis.neighbours, 100);
  const std::string cell =
      expect_input_error([] { default_scene({"analysis.lacey_cell=0.4"}); }, "analysis.lacey_cell");
  EXPECT_NE(cell.find("must be in [0.5, 100.0] largest particle diameters"), std::string::npos) << cell;
  expect_input_error([] { default_scene({"analysis.lacey_cell=101"}); }, "analysis.lacey_cell");
  const std::string count =
      expect_input_error([] { default_scene({"analysis.lacey_min_count=0"}); }, "analysis.lacey_min_count");
  EXPECT_NE(count.find("[1, 1000000]"), std::string::npos) << count;
  expect_input_error([] { default_scene({"analysis.lacey_min_count=2.5"}); }, "analysis.lacey_min_count");
  const std::string k = expect_input_error([] { default_scene({"analysis.neighbours=101"}); }, "analysis.neighbours");
  EXPECT_NE(k.find("[1, 100]"), std::string::npos) << k;
  const std::string on = expect_input_error([] { default_scene({"analysis.lacey=yes"}); }, "analysis.lacey");
  EXPECT_NE(on.find("expected true or false"), std::string::npos) << on;
  expect_input_error([] { default_scene({"analysis.doucet=1"}); }, "analysis.doucet");
  const std::string basis =
      expect_input_error([] { default_scene({"analysis.lacey_fraction=mass"}); }, "analysis.lacey_fraction");
  EXPECT_NE(basis.find("volume, count"), std::string::npos) << basis;
  expect_input_error([] { default_scene({"analysis.mixing_classes=mean"}); }, "analysis.mixing_classes");
}

TEST(SceneValidation, IntegersForFloatKeysButNotTheReverse) {
  EXPECT_EQ(default_scene({"stirrer.stroke=0", "material.youngs_modulus=10000000"}).material.youngs_modulus, 1e7);
  expect_input_error([] { default_scene({"particles.count=1e3"}); }, "particles.count");
}

}  // namespace
}  // namespace granmix::test
