// Bad-input fuzz test of the granmix program (see CMakeLists.txt). The cases are generated
// from one valid scene (checked to run first) by deterministic mutations:
//   missing    a required key or table deleted
//   type       a key's value replaced by a value of a wrong type
//   range      a key's value replaced by one outside its documented range (nan, inf, -0,
//              1e308, 1e12, ...)
//   truncated  the scene file cut at a random byte (the scene ends with [domain]'s required
//              `max` array, so every cut leaves it invalid)
//   unknown    unknown tables and keys
//   set        malformed --set overrides (garbage syntax, random text)
//   cli        malformed command lines
//   files      unreadable scene / --initial / --restart / analyze files (missing, a folder,
//              empty, text, random bytes, HDF5 files truncated at many sizes)
// Each case runs the real binary in a scratch folder with a timeout; it must exit with 2 and
// write one line of the documented form on stderr ("granmix: ...", or CLI11's line and its
// "Run with --help" hint) that names what it is about (the key, the file, the option: each case
// lists the names it accepts). A refused case leaves no output (o.h5 and its checkpoint), and
// the valid files the cases use (output and checkpoint of the base run and their copies) are
// compared byte for byte with pristine copies after every case. Before the bad cases, a
// positive control of every command-line family (scene file, --set, run options, info,
// --initial, --restart, analyze and its options), written like the bad cases (-o o.h5
// included), must exit with 0: a bad case is refused for what was mutated.
// The "absurd" set (values the documented ranges allow, e.g.
// domain.max = 1e308 or youngs_modulus = 1e308) must end within the timeout with 0, 2 (bad
// input, a message naming the key) or 3 (a guard trip, with its diagnostic), 0 and 3 with an
// output; never 1 (an internal failure, or a sanitizer's report in the instrumented build).
// The counts are printed.
#include "../spawn_child.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;

// The valid base scene: small and quick (50 particles, 0.002 s). [domain] comes last with the
// required array `max` as the very last line, so that any truncation before its closing bracket
// is invalid (an unterminated array, a missing key, or a missing [domain] table).
const char* const kBaseScene = R"([stirrer]
size = [0.04, 0.05]
start = [0.03, 0.0]
stroke = 0.1
period = 20.0

[particles]
count = 50
radius_min = 0.005
radius_max = 0.015
distribution = "uniform"
seed = 1

[material]
density = 700.0
youngs_modulus = 1e7
poisson_ratio = 0.2
shear_modulus = 3e6
damping_normal = 100.0
damping_tangential = 100.0
friction = 0.5

[wall_material]
youngs_modulus = 1e7
poisson_ratio = 0.2
shear_modulus = 3e6
damping_normal = 100.0
damping_tangential = 100.0
friction = 0.5

[contact]
normal = "hooke"
tangential_start = "touch"

[integrator]
scheme = "gear6"
skin = 0.001

[time]
dt = 1e-5
dt_safety = 0.05
dt_check = "refuse"
duration = 0.002
settle = 0.0

[physics]
gravity = [0.0, -10.0, 0.0]

[output]
file = "fuzz.h5"
snapshot_interval = 0.001
timeseries_interval = 0.001
checkpoint_interval = 0.001

[analysis]
rv = 0.03
window = [0.0, 0.002]

[guard]
max_overlap = 2.0
max_speed = 100.0
energy_jump = 1000.0

[ensemble]
velocity_perturbation = 1e-9
member = 1

[domain]
walls = ["x-", "x+", "y-", "z-", "z+"]
min = [0.0, 0.0, 0.0]
max = [0.2, 0.4, 0.2]
)";

struct Case {
  std::string category;
  std::string label;
  std::vector<std::string> args;
  std::string scene;  //!< written to the scene file first when non-empty
  bool write_scene = false;
  //! What the message must name: at least one of these (a key, a file, an option) appears in it.
  std::vector<std::string> names;
};

struct Outcome {
  int rc = 0;  //!< exit status, or -signal
  bool timed_out = false;
  std::string err;
  double seconds = 0;
};

std::string scratch() { return GRANMIX_FUZZ_SCRATCH; }

void write_file(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f << text;
}

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

//! The bytes of a file, or nothing when it cannot be read: a missing file never compares equal
//! to another missing file.
std::optional<std::string> file_bytes(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return std::nullopt;
  std::ifstream f(path, std::ios::binary);
  if (!f) return std::nullopt;
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

//! The documented form of a refusal on stderr: one line "granmix: ..." (the program's own
//! messages), or, for a command line CLI11 refuses, CLI11's one-line message followed by its
//! hint "Run with --help for more information.". Returns what is wrong, or "" when it fits.
std::string message_form_problem(const std::string& err) {
  if (err.empty()) return "no message";
  if (err.back() != '\n') return "the message does not end with a newline";
  std::vector<std::string> lines;
  std::istringstream in(err);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  const std::string hint = "Run with --help for more information.";
  if (lines.size() == 1 && lines[0].rfind("granmix: ", 0) == 0 && lines[0].size() > 9) return "";
  if (lines.size() == 2 && lines[1] == hint && !lines[0].empty() && lines[0].rfind("granmix: ", 0) != 0) return "";
  return "not one line of the documented form (" + std::to_string(lines.size()) + " lines)";
}

//! "" when the message names one of `names`, else what it should have named.
std::string naming_problem(const std::string& err, const std::vector<std::string>& names) {
  if (names.empty()) return "";
  for (const std::string& n : names)
    if (err.find(n) != std::string::npos) return "";
  std::string list;
  for (std::size_t i = 0; i < names.size() && i < 4; ++i) list += (i ? ", '" : "'") + names[i].substr(0, 40) + "'";
  return "the message names none of " + list + (names.size() > 4 ? ", ..." : "");
}

Outcome run(const std::vector<std::string>& args, double timeout_s) {
  const std::string out = scratch() + "/stdout.txt", err = scratch() + "/stderr.txt";
  std::vector<std::string> text{GRANMIX_EXE};
  text.insert(text.end(), args.begin(), args.end());
  const int out_fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int err_fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const std::string dir = scratch() + "/work";
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = granmix::testspawn::spawn_child(text, dir, out_fd, err_fd);
  ::close(out_fd);
  ::close(err_fd);
  Outcome o;
  if (pid < 0) {
    o.rc = 127;
    o.err = "could not start " + text[0] + " in " + dir;
    return o;
  }
  int status = 0;
  while (true) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > timeout_s) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      o.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  o.rc = WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? -WTERMSIG(status) : -1000;
  o.err = read_file(err);
  return o;
}

// --- the scene as lines, to edit one key ---

struct KeyLine {
  std::string table, key, value;
  std::size_t line;
};

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

std::vector<KeyLine> keys_of(const std::vector<std::string>& lines) {
  std::vector<KeyLine> keys;
  std::string table;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (l.empty()) continue;
    if (l[0] == '[') {
      table = l.substr(1, l.find(']') - 1);
      continue;
    }
    const auto eq = l.find(" = ");
    keys.push_back({table, l.substr(0, eq), l.substr(eq + 3), i});
  }
  return keys;
}

//! How a TOML syntax error names a line of the scene file: "scene.toml:LINE:" (line 0-based here).
std::string at_line(std::size_t line) { return "scene.toml:" + std::to_string(line + 1) + ":"; }

std::string with_value(const std::vector<std::string>& lines, const KeyLine& k, const std::string& value) {
  std::vector<std::string> copy = lines;
  copy[k.line] = k.key + " = " + value;
  return join(copy);
}

std::string without_line(const std::vector<std::string>& lines, std::size_t line) {
  std::vector<std::string> copy = lines;
  copy.erase(copy.begin() + static_cast<std::ptrdiff_t>(line));
  return join(copy);
}

std::string without_table(const std::vector<std::string>& lines, const std::string& table) {
  std::vector<std::string> copy;
  bool skipping = false;
  for (const auto& l : lines) {
    if (!l.empty() && l[0] == '[') skipping = l == "[" + table + "]";
    if (!skipping) copy.push_back(l);
  }
  return join(copy);
}

//! Values outside each key's documented range (apps/scenes/README.md): every one is invalid.
const std::map<std::string, std::vector<std::string>>& out_of_range() {
  static const std::vector<std::string> positive{"0", "-0.0", "-1", "nan", "inf", "-inf", "-1e308"};
  static const std::vector<std::string> non_negative{"-1", "-1e-300", "-1e308", "nan", "inf", "-inf"};
  static const std::map<std::string, std::vector<std::string>> m = {
      {"domain.min",
       {"[-1e30, 0.0, 0.0]", "[nan, 0.0, 0.0]", "[0.0, inf, 0.0]", "[0.0, 0.0, -inf]", "[0.3, 0.0, 0.0]",
        "[0.0, 0.5, 0.0]", "[1e308, 1e308, 1e308]", "[0.0, 0.0, 0.2]"}},
      // Absurd sizes (1e30 m: more than 1e6 largest diameters per axis) are bounded too.
      {"domain.max",
       {"[1e30, 0.4, 0.2]", "[1e30, 1e30, 1e30]", "[0.2, 1e30, 0.2]", "[1e4, 0.4, 1e4]", "[0.0, 0.4, 0.2]",
        "[-1.0, 0.4, 0.2]", "[nan, 0.4, 0.2]", "[inf, 0.4, 0.2]", "[-1e308, 0.4, 0.2]", "[0.2, 0.4, -0.0]"}},
      {"domain.walls", {"[\"x-\", \"x-\"]", "[\"top\"]", "[\"X-\"]", "[\"x-\", 1]", "[\"\"]"}},
      {"stirrer.size", {"[0.0, 0.05]", "[-0.0, 0.05]", "[0.04, -1.0]", "[nan, 0.05]", "[0.04, 1e308]", "[0.04, inf]"}},
      {"stirrer.start", {"[-1.0, 0.0]", "[0.2, 0.0]", "[1e308, 0.0]", "[0.03, nan]", "[-1e308, 0.0]", "[0.03, 0.4]"}},
      {"stirrer.stroke", {"-1", "-1e-300", "1e308", "0.2", "nan", "inf"}},
      {"stirrer.period", positive},
      {"particles.count",
       {"0", "-1", "-0", "1000001", "10000000", "10000001", "1000000000000", "9223372036854775807",
        "-9223372036854775808"}},
      {"particles.radius_min", {"0", "-0.0", "-1", "nan", "inf", "0.02", "1e308"}},
      {"particles.radius_max", {"0.004", "0.1", "1e308", "nan", "inf", "-1", "-0.0"}},
      {"particles.distribution", {"\"gaussian\"", "\"\"", "\"UNIFORM\"", "\"uniform \""}},
      {"particles.seed", {"-1", "-9223372036854775808"}},
      {"material.density", positive},
      {"material.youngs_modulus", positive},
      {"material.poisson_ratio", {"0.5", "-1", "1e308", "-1e308", "nan", "inf", "0.6", "-1.5"}},
      {"material.shear_modulus", positive},
      {"material.damping_normal", non_negative},
      {"material.damping_tangential", non_negative},
      {"material.friction", non_negative},
      {"wall_material.youngs_modulus", positive},
      {"wall_material.poisson_ratio", {"0.5", "-1", "1e308", "nan", "inf"}},
      {"wall_material.shear_modulus", positive},
      {"wall_material.damping_normal", non_negative},
      {"wall_material.damping_tangential", non_negative},
      {"wall_material.friction", non_negative},
      {"contact.normal", {"\"hook\"", "\"\"", "\"linear\"", "\"Hooke\""}},
      {"contact.tangential_start", {"\"Touch\"", "\"\"", "\"first\"", "\"steps\""}},
      {"integrator.scheme", {"\"Verlet\"", "\"\"", "\"gear5\"", "\"leapfrog\""}},
      {"integrator.skin", {"-1", "0.2", "1e308", "nan", "inf", "-1e-300"}},
      // 1e-4 s and 6e-5 s: above the time-step check's hard limit 0.2 t_R = 5.3e-5 s.
      {"time.dt", {"0", "-0.0", "-1", "nan", "inf", "\"fast\"", "\"AUTO\"", "1e308", "0.002", "1e-4", "6e-5"}},
      {"time.dt_check", {"\"no\"", "\"\"", "\"Refuse\"", "\"warning\"", "1", "true"}},
      {"guard.max_overlap", {"0", "-0.0", "-0.5", "2.0000001", "3", "nan", "inf", "1e308", "\"auto\""}},
      {"guard.max_speed", {"-1", "-1e-300", "nan", "inf", "-inf", "\"Auto\"", "\"off\"", "\"\""}},
      {"guard.energy_jump", {"-1", "0.5", "1", "1.0", "nan", "inf", "-inf", "1e-300"}},
      {"ensemble.velocity_perturbation", {"-1e-9", "-1e-300", "0.0011", "1e308", "nan", "inf", "\"small\""}},
      {"ensemble.member", {"-1", "1.5", "\"a\"", "true"}},
      {"time.dt_safety", {"0", "-0.0", "1.5", "1e308", "nan", "inf", "-1"}},
      {"time.duration", {"0", "-0.0", "-1", "nan", "inf", "1e308", "1e12"}},
      {"time.settle", {"-1", "-1e-300", "nan", "inf", "1e308", "1e12"}},
      {"physics.gravity", {"[nan, 0.0, 0.0]", "[0.0, inf, 0.0]", "[0.0, -1e309, 0.0]", "[0.0, 0.0]"}},
      {"output.file", {"\"\""}},
      {"output.snapshot_interval", {"0", "-0.0", "-1", "nan", "inf", "1e-6", "1e308"}},
      {"output.timeseries_interval", {"0", "-0.0", "-1", "nan", "inf", "1e-6", "1e308"}},
      {"output.checkpoint_interval", {"0", "-0.0", "-1", "nan", "inf", "1e-6", "1e308"}},
      {"analysis.rv", {"0", "-0.0", "-1", "nan", "inf"}},
      {"analysis.window", {"[1.0, 0.0]", "[-1.0, 1.0]", "[0.0, 0.0]", "[nan, 1.0]", "[0.0, inf]", "[-0.0, -0.0]"}},
  };
  return m;
}

//! Values the documented ranges allow but no one means: no crash, no hang.
const std::map<std::string, std::vector<std::string>>& absurd_in_range() {
  static const std::map<std::string, std::vector<std::string>> m = {
      {"domain.min", {"[-1e308, -1e308, -1e308]"}},
      {"domain.max", {"[1e308, 1e308, 1e308]", "[1e300, 0.4, 0.2]"}},
      {"stirrer.period", {"1e-308", "1e308"}},
      {"stirrer.size", {"[1e-300, 1e-300]"}},
      {"particles.radius_min", {"1e-300"}},
      {"particles.seed", {"9223372036854775807"}},
      {"material.density", {"1e-308", "1e308"}},
      {"material.youngs_modulus", {"1e308", "1e-308"}},
      {"material.shear_modulus", {"1e308", "1e-308"}},
      {"material.poisson_ratio", {"-0.999999999"}},
      {"material.damping_normal", {"1e308"}},
      {"material.friction", {"1e308"}},
      {"integrator.skin", {"1e-300", "0.0"}},
      {"time.dt", {"\"auto\"", "1e-300"}},
      {"time.dt_safety", {"1e-300"}},
      {"physics.gravity", {"[0.0, 1e308, 0.0]", "[1e300, 0.0, 0.0]", "[0.0, 10.0, 0.0]", "[1e-308, 0.0, 0.0]"}},
      {"analysis.rv", {"1e308", "1e-300"}},
      {"analysis.window", {"[0.0, 1e308]", "[1e307, 1e308]"}},
  };
  return m;
}

std::vector<Case> scene_cases() {
  const std::vector<std::string> lines = lines_of(kBaseScene);
  const std::vector<KeyLine> keys = keys_of(lines);
  std::vector<Case> cases;
  auto add = [&cases](const std::string& category, const std::string& label, const std::string& scene,
                      std::vector<std::string> names) {
    cases.push_back({category, label, {}, scene, true, std::move(names)});
  };
  // A truncated file is refused for its syntax (the message names the file) or for what the cut
  // removed (it names a key).
  std::vector<std::string> file_or_key{"scene.toml"};  // (a truncation can hit any line)
  for (const KeyLine& k : keys) file_or_key.push_back(k.table + "." + k.key);
  // Required keys and tables, deleted.
  const std::vector<std::string> required = {"domain.min",
                                             "domain.max",
                                             "particles.count",
                                             "particles.radius_min",
                                             "particles.radius_max",
                                             "material.density",
                                             "material.youngs_modulus",
                                             "material.poisson_ratio",
                                             "material.shear_modulus",
                                             "material.damping_normal",
                                             "material.damping_tangential",
                                             "material.friction",
                                             "stirrer.size",
                                             "stirrer.start",
                                             "stirrer.stroke",
                                             "stirrer.period"};
  for (const KeyLine& k : keys)
    if (std::find(required.begin(), required.end(), k.table + "." + k.key) != required.end())
      add("missing", k.table + "." + k.key, without_line(lines, k.line), {k.table + "." + k.key});
  for (const std::string t : {"domain", "particles", "material"})
    add("missing", "[" + t + "]", without_table(lines, t), {t});

  // Wrong types for every key.
  for (const KeyLine& k : keys) {
    const bool text = k.value[0] == '"';
    std::vector<std::string> wrong = {"{ a = 1 }", "1979-05-27", "[1, 2, 3, 4]", "true"};
    if (text) {
      wrong.insert(wrong.end(), {"5", "[\"a\"]", "1.5"});
    } else if (k.value[0] == '[') {
      wrong.insert(wrong.end(), {"\"text\"", "5"});
    } else {
      wrong.insert(wrong.end(), {"\"text\"", "[]"});
    }
    if (k.table + "." + k.key == "particles.count" || k.key == "seed" || k.key == "member")
      wrong.insert(wrong.end(), {"1.5", "1e12", "50.0"});
    for (const std::string& w : wrong)
      add("type", k.table + "." + k.key + " = " + w, with_value(lines, k, w), {k.table + "." + k.key, at_line(k.line)});
  }
  // Out-of-range values.
  for (const KeyLine& k : keys) {
    const auto it = out_of_range().find(k.table + "." + k.key);
    if (it == out_of_range().end()) continue;
    for (const std::string& v : it->second)
      add("range", it->first + " = " + v, with_value(lines, k, v), {it->first, at_line(k.line)});
  }
  // Truncations (before the final ']').
  const std::string base = kBaseScene;
  const std::size_t last = base.rfind(']');
  std::mt19937_64 rng(20240611);
  std::vector<std::size_t> cuts{0, 1, last, last - 1};
  for (int i = 0; i < 150; ++i) cuts.push_back(static_cast<std::size_t>(rng() % last));
  for (std::size_t c : cuts) add("truncated", "first " + std::to_string(c) + " bytes", base.substr(0, c), file_or_key);
  // Unknown tables (prepended) and keys (inserted into their table).
  // Unknown tables: the message names the table (or, for TOML that does not parse, the file).
  const std::vector<std::pair<std::string, std::string>> unknown_tables = {
      {"[foo]\nx = 1\n", "foo"}, {"[Domain]\nx = 1\n", "Domain"}, {"[domain.extra]\nx = 1\n", "extra"},
      {"x = 1\n", "'x'"},        {"[[extra]]\nx = 1\n", "extra"}, {"[materials]\ndensity = 700.0\n", "materials"},
      {"[]\n", "scene.toml"},    {"[ ]\nx = 1\n", "scene.toml"}};
  for (const auto& [t, name] : unknown_tables)
    add("unknown", "table " + t.substr(0, t.find('\n')), t + "\n" + base, {name, "scene.toml"});
  const std::vector<std::array<std::string, 3>> unknown_keys = {{"time", "durattion = 1.0", "durattion"},
                                                                {"output", "files = \"a.h5\"", "files"},
                                                                {"physics", "g = [0.0, -10.0, 0.0]", "physics.g"},
                                                                {"analysis", "window2 = [0.0, 1.0]", "window2"},
                                                                {"domain", "walls2 = []", "walls2"},
                                                                {"particles", "file = \"bed.csv\"", "particles.file"},
                                                                {"material", "colour = \"red\"", "colour"},
                                                                {"stirrer", "speed = 1.0", "speed"},
                                                                {"contact", "tangential = \"mindlin\"", "tangential"},
                                                                {"integrator", "order = 6", "order"},
                                                                {"time", "dt.x = 1", "time.dt"},
                                                                {"output", "\"\" = 1", "output"}};
  for (const auto& [table, line, name] : unknown_keys) {
    std::vector<std::string> copy = lines;
    const auto at = std::find(copy.begin(), copy.end(), "[" + table + "]");
    const auto inserted = static_cast<std::size_t>(at - copy.begin()) + 1;
    copy.insert(at + 1, line);
    // (A key that TOML refuses is named by its line, or by the next, which it made invalid.)
    add("unknown", "[" + table + "] " + line, join(copy), {name, at_line(inserted), at_line(inserted + 1)});
  }
  add("unknown", "duplicate key", base + "max = [0.2, 0.4, 0.2]\n", {"scene.toml"});
  add("unknown", "duplicate table", base + "[time]\nduration = 1.0\n", {"scene.toml"});
  return cases;
}

std::vector<Case> override_cases() {
  std::vector<std::string> bad = {"",
                                  "=",
                                  "==",
                                  "a",
                                  "a=",
                                  "=1",
                                  ".=1",
                                  "a.=1",
                                  ".b=1",
                                  "a.b.c=1",
                                  "time.duration==1",
                                  "time.duration=[1,",
                                  "time.duration={",
                                  "time.=5",
                                  "time.duration=1 2",
                                  "time.duration=\"x",
                                  "nosuch.key=1",
                                  "time.nosuch=1",
                                  "time.duration=1e99999",
                                  "time.duration=0x",
                                  "time=5",
                                  "time.duration=inf",
                                  "time.duration=nan",
                                  "time.duration=-0.5",
                                  "time.duration=-1e-300",
                                  "domain.min=[0,0]",
                                  "time.duration=\xc3\xa9",
                                  "\xff\xfe=1",
                                  "time.duration=5\nx=1",
                                  "output.file=",
                                  "time.dt=autox",
                                  "particles.count=1e12",
                                  "particles.count=1000000000000",
                                  "particles.count=99999999999999999999",
                                  "particles.count=-0",
                                  "time.duration=1e308",
                                  "material.friction=-1e-300",
                                  "contact.normal=",
                                  "contact.normal=[]",
                                  "physics.gravity=[1e309,0,0]",
                                  "analysis.window=[5,1]",
                                  std::string(10000, 'k') + "=1",
                                  "time.duration=" + std::string(100000, '1'),
                                  "time." + std::string(5000, 'd') + "=1"};
  std::mt19937_64 rng(7);
  const std::string alphabet = "abcdefghijklmnopqrstuvwxyz.=[]{}\"'#,-+0123456789 \t\\";
  for (int i = 0; i < 60; ++i) {
    std::string s;
    const std::size_t n = 1 + rng() % 40;
    for (std::size_t k = 0; k < n; ++k) s += alphabet[rng() % alphabet.size()];
    bad.push_back(s);
  }
  std::vector<Case> cases;
  for (const std::string& b : bad) {
    // The message names the override (its text, or '' when empty) or the key it sets.
    std::vector<std::string> names{b.empty() ? std::string("''") : b.substr(0, 30)};
    const std::string key = b.substr(0, b.find('='));
    if (key.find('.') != std::string::npos && key.find('.') > 0) names.push_back(key.substr(0, 30));
    // On the built-in paper scene and on the base scene file.
    cases.push_back({"set",
                     "--set '" + b.substr(0, 60) + "'",
                     {"run", "--set", b, "-q", "--threads", "1", "-o", "o.h5"},
                     "",
                     false,
                     names});
    cases.push_back({"set",
                     "scene + --set '" + b.substr(0, 60) + "'",
                     {"run", "SCENE", "--set", b, "-q", "--threads", "1", "-o", "o.h5"},
                     "",
                     false,
                     names});
  }
  return cases;
}

std::vector<Case> cli_cases() {
  // Each bad command line with what its message must name (the option, the command, the file).
  using Names = std::vector<std::string>;
  const std::vector<std::pair<std::vector<std::string>, Names>> bad = {
      {{}, {"subcommand"}},
      {{"frobnicate"}, {"frobnicate"}},
      {{"-"}, {"'-'", "-"}},
      {{"--"}, {"--"}},
      {{"--bogus"}, {"--bogus"}},
      {{"RUN"}, {"RUN"}},
      {{"run", "--bogus"}, {"--bogus"}},
      {{"run", "--threads", "0"}, {"--threads"}},
      {{"run", "--threads", "-1"}, {"--threads"}},
      {{"run", "--threads", "abc"}, {"--threads"}},
      {{"run", "--threads", "1e9"}, {"--threads"}},
      {{"run", "--threads", "99999999999"}, {"--threads"}},
      {{"run", "--threads", ""}, {"--threads"}},
      {{"run", "--threads"}, {"--threads"}},
      {{"run", "--backend", "cuda"}, {"--backend"}},
      {{"run", "--backend", ""}, {"--backend"}},
      {{"run", "--backend", "SERIAL"}, {"--backend"}},
      {{"run", "--backend"}, {"--backend"}},
      {{"run", "-o", ""}, {"--output", "-o"}},
      {{"run", "-o"}, {"--output", "-o"}},
      {{"run", "--set"}, {"--set"}},
      {{"run", "a.toml", "b.toml"}, {"b.toml"}},
      {{"run", "--initial"}, {"--initial"}},
      {{"run", "--restart"}, {"--restart"}},
      {{"run", "--restart", "x.h5", "--initial", "y.h5"}, {"--initial"}},
      {{"run", "--restart", "x.h5", "--settle-only"}, {"--settle-only"}},
      {{"run", "--restart", "x.h5", "SCENE"}, {"scene", "--restart"}},
      {{"run", "--quiet=5"}, {"--quiet", "quiet was given"}},  // CLI11 names a flag without its dashes
      {{"run", "--settle-only=2"}, {"--settle-only", "settle-only was given"}},
      {{"info", "--threads", "0"}, {"--threads"}},
      {{"info", "--bogus"}, {"--bogus"}},
      {{"info", "extra"}, {"extra"}},
      {{"analyze"}, {"file"}},
      {{"analyze", "a.h5", "b.h5"}, {"b.h5"}},
      {{"analyze", "OUTPUT", "--window"}, {"--window", "the window"}},
      {{"analyze", "OUTPUT", "--window", "1"}, {"--window", "the window"}},
      {{"analyze", "OUTPUT", "--window", "a", "b"}, {"--window", "the window"}},
      {{"analyze", "OUTPUT", "--window", "2", "1"}, {"--window", "the window"}},
      {{"analyze", "OUTPUT", "--window", "-1", "1"}, {"--window", "the window"}},
      {{"analyze", "OUTPUT", "--window", "nan", "1"}, {"--window", "the window"}},
      {{"analyze", "OUTPUT", "--window", "0", "inf"}, {"--window", "the window"}},
      {{"analyze", "OUTPUT", "--window", "1e300", "1e301"}, {"--window", "the window"}},
      {{"analyze", "OUTPUT", "--rv"}, {"--rv"}},
      {{"analyze", "OUTPUT", "--rv", "0"}, {"--rv"}},
      {{"analyze", "OUTPUT", "--rv", "-0"}, {"--rv"}},
      {{"analyze", "OUTPUT", "--rv", "nan"}, {"--rv"}},
      {{"analyze", "OUTPUT", "--rv", "inf"}, {"--rv"}},
      {{"analyze", "OUTPUT", "--rv", "x"}, {"--rv"}},
      {{"analyze", "OUTPUT", "--bogus"}, {"--bogus"}},
      {{"run", "--restart", "CHECKPOINT", "--set", "material.friction=0.1"}, {"material.friction"}},
      {{"run", "--restart", "CHECKPOINT", "--set", "time.duration=0.001"}, {"time.duration"}},
      {{"run", "--restart", "CHECKPOINT", "--set", "time.duration=nan"}, {"time.duration"}},
      {{"run", "--restart", "CHECKPOINT", "--set", "time.duration=1e308"}, {"time.duration"}},
      {{"run", "--restart", "CHECKPOINT", "--set", "output.checkpoint_interval=-1"}, {"output.checkpoint_interval"}},
      {{"run", "--restart", "CHECKPOINT", "-o", "CHECKPOINT"}, {"good.checkpoint.h5"}},
      {{"run", "--restart", "CHECKPOINT"}, {"time.duration"}},  // already at its duration
      {{"run", "--initial", "OUTPUT", "-o", "OUTPUT"}, {"good.h5"}},
      {{"run", "--initial", "CHECKPOINT"}, {"good.checkpoint.h5"}},  // a checkpoint has no snapshots
  };
  std::vector<Case> cases;
  for (const auto& [b, names] : bad) {
    std::string label;
    for (const auto& a : b) label += (label.empty() ? "" : " ") + (a.empty() ? std::string("''") : a);
    cases.push_back({"cli", label.empty() ? "(no arguments)" : label, b, "", false, names});
  }
  return cases;
}

std::vector<Case> file_cases(const std::string& output, const std::string& checkpoint) {
  const std::string w = scratch() + "/work/";
  std::vector<Case> cases;
  // Unreadable or broken files of every kind.
  write_file(w + "empty.toml", "");
  write_file(w + "text.h5", "x,y,z\n1,2,3\n");
  write_file(w + "empty.h5", "");
  std::mt19937_64 rng(99);
  std::string bytes(4096, '\0');
  for (char& c : bytes) c = static_cast<char>(rng() & 0xff);
  write_file(w + "random.toml", bytes);
  write_file(w + "random.h5", bytes);
  write_file(w + "nul.toml", std::string("[domain]\0min = [0,0,0]\n", 24));
  write_file(w + "long.toml", std::string(1 << 20, 'a'));
  write_file(w + "latin1.toml", "[domain]\nmin = [0.0, 0.0, 0.0] # \xe9\xe8\n");
  fs::create_directories(w + "folder.toml");
  fs::create_directories(w + "folder.h5");
  for (const std::string f : {"missing.toml", "no/such/dir/scene.toml", "folder.toml", "empty.toml", "random.toml",
                              "nul.toml", "long.toml", "latin1.toml", "/dev/null", "/", "."})
    cases.push_back({"files", "scene " + f, {"run", f, "-q", "--threads", "1", "-o", "o.h5"}, "", false, {f}});
  std::vector<std::string> broken_h5 = {"missing.h5", "folder.h5", "empty.h5", "text.h5", "random.h5", "/dev/null"};
  // HDF5 files truncated at many sizes.
  for (const auto& [source, stem] :
       {std::pair{output, std::string("out")}, std::pair{checkpoint, std::string("ckpt")}}) {
    const std::string data = read_file(source);
    std::vector<std::size_t> sizes{0, 1, 7, 8, 96, 512, 2048};
    for (int k = 1; k < 20; ++k) sizes.push_back(data.size() * static_cast<std::size_t>(k) / 20);
    sizes.push_back(data.size() - 1);
    for (std::size_t s : sizes) {
      const std::string name = stem + "-" + std::to_string(s) + ".h5";
      write_file(w + name, data.substr(0, s));
      broken_h5.push_back(name);
    }
  }
  for (const std::string& f : broken_h5) {
    cases.push_back({"files",
                     "--initial " + f,
                     {"run", "SCENE", "--initial", f, "-q", "--threads", "1", "-o", "o.h5"},
                     "",
                     false,
                     {f}});
    cases.push_back({"files",
                     "--restart " + f,
                     {"run", "--restart", f, "--set", "time.duration=1", "-q", "--threads", "1"},
                     "",
                     false,
                     {f}});
    cases.push_back({"files", "analyze " + f, {"analyze", f}, "", false, {f}});
  }
  return cases;
}

//! The arguments with the placeholders replaced: SCENE (the base scene, written again),
//! OUTPUT and CHECKPOINT (the valid output and checkpoint of the base run, copies).
std::vector<std::string> resolve_args(std::vector<std::string> args) {
  for (std::string& a : args) {
    if (a == "SCENE") {
      write_file(scratch() + "/work/base.toml", kBaseScene);
      a = "base.toml";
    } else if (a == "OUTPUT") {
      a = "good.h5";
    } else if (a == "CHECKPOINT") {
      a = "good.checkpoint.h5";
    }
  }
  return args;
}

//! The files of the work folder that no case may change, and the pristine copies (outside
//! the work folder) they are compared with after every case.
const std::vector<std::string> kGuarded = {"good.h5", "good.checkpoint.h5", "fuzz.h5", "fuzz.checkpoint.h5"};

//! The pristine bytes of a guarded file (read once).
const std::optional<std::string>& pristine(const std::string& f) {
  static std::map<std::string, std::optional<std::string>> cache;
  const auto it = cache.find(f);
  if (it != cache.end()) return it->second;
  return cache[f] = file_bytes(scratch() + "/pristine/" + f);
}

std::string guarded_problem() {
  std::string problems;
  for (const std::string& f : kGuarded) {
    const auto now = file_bytes(scratch() + "/work/" + f);
    const auto& before = pristine(f);
    if (!before) return "the pristine copy of " + f + " is missing";
    if (!now)
      problems += " " + f + " removed;";
    else if (*now != *before)
      problems += " " + f + " changed;";
  }
  return problems;
}

TEST(Fuzz, BadInputAlwaysEndsWithExitCode2AndAMessage) {
  fs::remove_all(scratch());
  fs::create_directories(scratch() + "/work");
  fs::create_directories(scratch() + "/pristine");
  const std::string work = scratch() + "/work/";
  const std::string scene = work + "scene.toml";
  const auto t0 = std::chrono::steady_clock::now();

  // The base scene is valid and runs (so the mutations are what makes the cases bad); its
  // output and checkpoint are the valid HDF5 files the file cases truncate and misuse.
  write_file(scene, kBaseScene);
  const Outcome base = run({"run", "scene.toml", "-q", "--threads", "1"}, 60);
  ASSERT_EQ(base.rc, 0) << base.err;
  const std::string output = work + "fuzz.h5", checkpoint = work + "fuzz.checkpoint.h5";
  ASSERT_TRUE(fs::exists(output) && fs::exists(checkpoint));
  fs::copy_file(output, work + "good.h5");
  fs::copy_file(checkpoint, work + "good.checkpoint.h5");
  for (const std::string& f : kGuarded) fs::copy_file(work + f, scratch() + "/pristine/" + f);
  ASSERT_EQ(guarded_problem(), "");

  // Positive controls: a valid command line of every family the bad cases mutate, written
  // as they are (same options, -o o.h5 where they have it), exits with 0 and writes its output.
  // So a bad case is refused for what was mutated, not for the rest of its command line.
  write_file(work + "base.toml", kBaseScene);
  fs::copy_file(output, work + "ctl.h5");
  fs::copy_file(output, work + "ctl2.h5");
  // The restart control continues the output its checkpoint names (fuzz.h5, beside it) and
  // writes the checkpoint again: copies of both in a folder of their own.
  fs::create_directories(work + "ctl");
  fs::copy_file(output, work + "ctl/fuzz.h5");
  fs::copy_file(checkpoint, work + "ctl/fuzz.checkpoint.h5");
  struct Control {
    std::string family;
    std::vector<std::string> args;
    std::string writes;  //!< the file it must write (removed first)
  };
  const std::vector<Control> controls = {
      {"scene file", {"run", "scene.toml", "-q", "--threads", "1", "-o", "o.h5"}, "o.h5"},
      {"--set, paper scene",
       {"run", "--set", "particles.count=50", "--set", "time.settle=0", "--set", "time.duration=0.002", "-q",
        "--threads", "1", "-o", "o.h5"},
       "o.h5"},
      {"scene + --set",
       {"run", "base.toml", "--set", "time.duration=0.003", "-q", "--threads", "1", "-o", "o.h5"},
       "o.h5"},
      {"cli: run options", {"run", "base.toml", "--backend", "serial", "--threads", "1", "-q", "-o", "o.h5"}, "o.h5"},
      {"cli: info", {"info", "--threads", "1"}, ""},
      {"files: --initial", {"run", "base.toml", "--initial", "good.h5", "-q", "--threads", "1", "-o", "o.h5"}, "o.h5"},
      {"files: --restart",
       {"run", "--restart", "ctl/fuzz.checkpoint.h5", "--set", "time.duration=0.003", "-q", "--threads", "1"},
       ""},
      {"files: analyze", {"analyze", "ctl.h5"}, ""},
      {"analyze options", {"analyze", "ctl2.h5", "--window", "0", "0.002", "--rv", "0.03"}, ""},
  };
  for (const Control& c : controls) {
    if (!c.writes.empty()) fs::remove(work + c.writes);
    const auto before = file_bytes(work + c.args[1]);
    const Outcome o = run(c.args, 60);
    EXPECT_EQ(o.rc, 0) << "positive control (" << c.family << ") failed: " << o.err;
    if (!c.writes.empty()) {
      EXPECT_TRUE(fs::is_regular_file(work + c.writes)) << c.family << ": no " << c.writes;
    }
    if (c.family == "files: --restart") {
      EXPECT_NE(file_bytes(work + "ctl/fuzz.h5"), file_bytes(output)) << "the restart did not continue its output";
    }
    if (c.args[0] == "analyze") {
      EXPECT_NE(file_bytes(work + c.args[1]), before) << c.family << ": no results stored";
    }
  }
  ASSERT_EQ(guarded_problem(), "") << "a positive control changed a guarded file";

  std::vector<Case> cases = scene_cases();
  for (auto* more : {&override_cases, &cli_cases}) {
    const std::vector<Case> c = (*more)();
    cases.insert(cases.end(), c.begin(), c.end());
  }
  const std::vector<Case> files = file_cases(output, checkpoint);
  cases.insert(cases.end(), files.begin(), files.end());

  std::map<std::string, std::map<std::string, int>> table;  // category -> outcome -> count
  std::vector<std::string> failures;
  double slowest = 0;
  std::string slowest_label;
  for (Case& c : cases) {
    if (c.write_scene) {
      write_file(scene, c.scene);
      c.args = {"run", "scene.toml", "-q", "--threads", "1", "-o", "o.h5"};
    }
    c.args = resolve_args(c.args);
    fs::remove(work + "o.h5");
    fs::remove(work + "o.checkpoint.h5");
    const Outcome o = run(c.args, 20);
    if (o.seconds > slowest) {
      slowest = o.seconds;
      slowest_label = c.category + ": " + c.label;
    }
    std::string outcome, detail;
    if (o.timed_out)
      outcome = "hang (timeout)";
    else if (o.rc < 0)
      outcome = "crash (signal " + std::to_string(-o.rc) + ")";
    else if (o.rc != 2)
      outcome = "exit " + std::to_string(o.rc);
    else if (!(detail = message_form_problem(o.err)).empty())
      outcome = "exit 2, malformed message";
    else if (!(detail = naming_problem(o.err, c.names)).empty())
      outcome = "exit 2, message names nothing";
    else
      outcome = "exit 2 + message";
    // A refused run writes no output, and the valid files it was given stay as they were.
    const std::string guarded = guarded_problem();
    if (outcome == "exit 2 + message") {
      if (fs::exists(work + "o.h5") || fs::exists(work + "o.checkpoint.h5")) {
        outcome = "exit 2, left an output";
        detail = "o.h5 or o.checkpoint.h5 exists after the refusal";
      } else if (!guarded.empty()) {
        outcome = "exit 2, changed a guarded file";
        detail = guarded;
      }
    } else if (!guarded.empty()) {
      detail += " (and" + guarded + ")";
    }
    ++table[c.category][outcome];
    if (outcome != "exit 2 + message")
      failures.push_back(c.category + ": " + c.label + " -> " + outcome + (detail.empty() ? "" : " (" + detail + ")") +
                         ": " + o.err.substr(0, 300));
    // Put back what a failing case damaged, so the next cases are judged on their own.
    if (!guarded.empty())
      for (const std::string& f : kGuarded) {
        if (file_bytes(work + f) != pristine(f)) {
          fs::remove(work + f);
          fs::copy_file(scratch() + "/pristine/" + f, work + f);
        }
      }
  }

  // Absurd values inside the documented ranges: a normal exit, never a crash or a hang.
  const std::vector<std::string> lines = lines_of(kBaseScene);
  std::map<std::string, int> absurd;
  std::vector<std::string> absurd_failures;
  int absurd_count = 0;
  // A refusal names a key: often another than the absurd one (the time-step check names
  // time.dt when a tiny radius makes the contact time short; a tiny dt makes an interval too
  // many steps).
  std::vector<std::string> every_key;
  for (const KeyLine& k : keys_of(lines)) every_key.push_back(k.table + "." + k.key);
  for (const KeyLine& k : keys_of(lines)) {
    const auto it = absurd_in_range().find(k.table + "." + k.key);
    if (it == absurd_in_range().end()) continue;
    for (const std::string& v : it->second) {
      write_file(scene, with_value(lines, k, v));
      fs::remove(work + "o.h5");
      const Outcome o = run({"run", "scene.toml", "-q", "--threads", "1", "-o", "o.h5"}, 20);
      ++absurd_count;
      std::string outcome = o.timed_out ? "hang (timeout)"
                            : o.rc < 0  ? "crash (signal " + std::to_string(-o.rc) + ")"
                                        : "exit " + std::to_string(o.rc);
      ++absurd[outcome];
      // 3: the stability guard stopped a run the values make unstable (gravity = 1e308). Not 1:
      // that is the code of an internal failure, and of a sanitizer's report in the
      // instrumented build (undefined behaviour on the way to the guard). A refusal (2) is
      // one line of the documented form naming the key; 0 and 3 leave an output.
      std::string problem;
      if (o.timed_out || o.rc < 0 || o.rc == 1 || o.rc > 3)
        problem = outcome;
      else if (o.rc == 2 && !message_form_problem(o.err).empty())
        problem = "exit 2, " + message_form_problem(o.err);
      else if (o.rc == 2 && !naming_problem(o.err, every_key).empty())
        problem = "exit 2, " + naming_problem(o.err, every_key);
      else if (o.rc == 3 && o.err.empty())
        problem = "exit 3 without a diagnostic";
      else if ((o.rc == 0 || o.rc == 3) && !fs::is_regular_file(work + "o.h5"))
        problem = outcome + " without an output";
      if (!problem.empty())
        absurd_failures.push_back(it->first + " = " + v + " -> " + problem + ": " + o.err.substr(0, 300));
      std::printf("  absurd %s = %s: %s%s%s\n", it->first.c_str(), v.c_str(), outcome.c_str(), o.rc ? ": " : "",
                  o.rc ? o.err.substr(0, o.err.find('\n')).substr(0, 160).c_str() : "");
    }
  }

  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("granmix fuzz: %zu positive controls, %zu bad-input cases in %.1f s (slowest %.2f s: %s)\n",
              controls.size(), cases.size(), total, slowest, slowest_label.c_str());
  for (const auto& [category, outcomes] : table) {
    int n = 0;
    for (const auto& [o, k] : outcomes) n += k;
    std::printf("  %-10s %4d:", category.c_str(), n);
    for (const auto& [o, k] : outcomes) std::printf("  %s %d", o.c_str(), k);
    std::printf("\n");
  }
  std::printf("  absurd in-range values %d:", absurd_count);
  for (const auto& [o, k] : absurd) std::printf("  %s %d", o.c_str(), k);
  std::printf("\n");
  for (const std::string& f : failures) ADD_FAILURE() << f;
  for (const std::string& f : absurd_failures) ADD_FAILURE() << "absurd: " << f;
  // No bound on the total time: it is 12 s in the Release build and 130-240 s under the
  // sanitizers, depending on the machine and the hour, and a bound between the two made the
  // test's verdict depend on the machine. Each case has its own hang limit above.
  EXPECT_GE(cases.size(), 500u);
}

}  // namespace
