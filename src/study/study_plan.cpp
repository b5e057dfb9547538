// What a study will run (see study_plan.hpp).
#include "study/study_plan.hpp"

#include "study/fingerprint.hpp"

#include <driver/restart.hpp>
#include <driver/run_job.hpp>
#include <scene/input_error.hpp>
#include <scene/scene.hpp>
#include <scene/number_text.hpp>

#include <filesystem>
#include <map>
#include <set>

namespace granmix::study {

namespace fs = std::filesystem;

namespace {

//! How a run from the bed starts, part of its fingerprint (the identity a continuation's marker
//! names its base by).
constexpr const char* kRunStart =
    "--initial-checkpoint bed.checkpoint.h5 (with contact history; re-settled when the forces at rest differ)";

std::string self_executable() {
  std::error_code ec;
  const auto p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the granmix binary (/proc/self/exe)");
  return p.string();
}

std::vector<std::string> texts(const std::vector<Override>& overrides) {
  std::vector<std::string> out;
  for (const auto& o : overrides) out.push_back(o.text());
  return out;
}

//! The scene a child will run, resolved here so that a bad override stops the study before any work.
Scene resolve(const StudySpec& spec, const std::vector<std::string>& overrides, bool settle_only) {
  RunOptions o;
  o.scene_file = spec.scene_file;
  o.overrides = overrides;
  o.settle_only = settle_only;
  return resolve_scene(o);
}

std::string canonical(Scene s) {
  s.output.file = "-";  // where a run writes is not part of what it computes
  return to_toml(s);
}

std::vector<std::string> run_arguments(const StudySpec& spec, const std::vector<std::string>& overrides) {
  std::vector<std::string> args;
  if (!spec.scene_file.empty()) args.push_back(spec.scene_file);
  for (const auto& o : overrides) args.insert(args.end(), {"--set", o});
  return args;
}

std::string member_name(const std::string& setting, int member, bool suffixed) {
  return suffixed ? setting + "_m" + std::to_string(member) : setting;
}

}  // namespace

std::string canonical_scene_text(const std::string& resolved_scene_toml, const std::string& origin) {
  return canonical(parse_scene(resolved_scene_toml, {}, origin));
}

std::string run_fingerprint(const StudyPlan& plan, const PlannedRun& run, const std::string& bed_fingerprint) {
  const std::string start =
      run.continues ? "continues " + run_fingerprint(plan, plan.runs[*run.continues], bed_fingerprint) : kRunStart;
  return fingerprint_of(run.scene_toml + "\nbed " + bed_fingerprint + "\n" + start);
}

StudyPlan plan_study(const StudyOptions& options) {
  StudyPlan plan;
  plan.spec = load_study_file(options.study_file);
  for (const std::string& o : options.overrides) plan.spec.base.push_back(parse_override_text(o));
  for (const std::string& o : options.slurm) set_slurm_setting_text(plan.spec.slurm, o);
  const int modes = !options.emit_slurm.empty() + options.settle_only + !options.only.empty() + options.collect_only +
                    options.print_unfinished;
  if (modes > 1)
    throw InputError("--collect-only",
                     "study error: --emit-slurm, --settle-only, --only, --collect-only and "
                     "--print-unfinished exclude each other; give one of them");
  const StudySpec& spec = plan.spec;
  if (options.jobs < 1) throw InputError("--jobs", "study error: --jobs must be >= 1");
  if (options.threads_per_job < 1) throw InputError("--threads-per-job", "study error: --threads-per-job must be >= 1");
  plan.out_dir =
      fs::absolute(options.out_dir.empty() ? "study_" + spec.name : options.out_dir).lexically_normal().string();
  plan.granmix = self_executable();

  std::vector<std::string> settle_overrides = texts(spec.base);
  for (const auto& o : spec.settle) settle_overrides.push_back(o.text());
  const Scene bed_scene = resolve(spec, settle_overrides, true);
  if (!(bed_scene.time.settle > 0))
    throw InputError("time.settle", "study error: time.settle = " + scene_detail::format_double(bed_scene.time.settle) +
                                        ": the study settles one bed; give time.settle > 0 (in [settle] set)");
  plan.settle_args = run_arguments(spec, settle_overrides);
  plan.bed_scene_toml = canonical(bed_scene);

  std::map<std::string, std::size_t> by_scene;                   // canonical scene -> index into plan.runs
  std::map<std::string, std::size_t> setting_of;                 // setting name -> index into plan.settings
  std::map<std::string, std::vector<std::string>> overrides_of;  // setting name -> its overrides
  std::set<std::string> keys;
  // The runs from the bed first, then the continuations (their bases are planned by then).
  std::vector<const RunSpec*> order;
  for (const bool continuation : {false, true})
    for (const RunSpec& run : spec.runs)
      if (run.continues.empty() != continuation) order.push_back(&run);
  for (const RunSpec* run_spec : order) {
    const RunSpec& run = *run_spec;
    const RunSpec* base = nullptr;
    for (const RunSpec& b : spec.runs)
      if (!run.continues.empty() && b.name == run.continues) base = &b;
    const int base_members = base ? (base->members > 0 ? base->members : spec.members) : 0;
    const int members = run.members > 0 ? run.members : (base ? base_members : spec.members);
    const bool suffixed = members > 1 || base_members > 1;
    plan.ensembles = plan.ensembles || members > 1;

    // A continuation's scene: its base's, with its own overrides (the restart's keys only).
    std::vector<std::string> overrides = base ? overrides_of.at(base->name) : texts(spec.base);
    if (!base)
      for (const auto& o : run.overrides) overrides.push_back(o.text());
    for (const auto& o : run.overrides) keys.insert(o.key);
    overrides_of[run.name] = overrides;

    Setting setting;
    setting.name = run.name;
    for (int m = suffixed ? 1 : 0; m <= (suffixed ? members : 0); ++m) {
      std::vector<std::string> member_overrides = overrides;
      if (suffixed) member_overrides.push_back("ensemble.member=" + std::to_string(m));
      // A continuation runs what a restart of its base's member makes of the base's scene.
      const Scene scene = base ? continued_scene(resolve(spec, member_overrides, false), texts(run.overrides),
                                                 "the continuation " + run.name)
                               : resolve(spec, member_overrides, false);
      if (members > 1 && !(scene.ensemble.velocity_perturbation > 0))
        throw InputError("members", "study error: " + run.name + ": members = " + std::to_string(members) +
                                        " of an unperturbed scene would be " + std::to_string(members) +
                                        " identical runs; set ensemble.velocity_perturbation > 0 (e.g. 1e-9 m/s in "
                                        "[study] set)");
      const std::string text = canonical(scene);
      const std::string name = member_name(run.name, m, suffixed);
      const auto found = by_scene.find(text);
      if (found != by_scene.end() && !base) {
        plan.runs[found->second].aliases.push_back(name);
        setting.runs.push_back(found->second);
        continue;
      }
      PlannedRun p;
      p.name = name;
      p.setting = run.name;
      p.member = m;
      p.scene_toml = text;
      if (base) {
        const Setting& b = plan.settings[setting_of.at(base->name)];
        p.continues = b.runs.at(static_cast<std::size_t>(suffixed ? m - 1 : 0));
        p.start = "continues " + plan.runs[*p.continues].name;
        p.continue_overrides = texts(run.overrides);
      } else {
        p.start = "bed";
        p.run_args = run_arguments(spec, member_overrides);
        by_scene[text] = plan.runs.size();
      }
      setting.runs.push_back(plan.runs.size());
      plan.runs.push_back(std::move(p));
    }
    // A setting whose members are all another's is that setting under another name.
    bool alias = false;
    for (Setting& other : plan.settings)
      if (other.runs == setting.runs) {
        other.aliases.push_back(setting.name);
        setting_of[setting.name] = setting_of.at(other.name);
        alias = true;
        break;
      }
    if (!alias) {
      setting_of[setting.name] = plan.settings.size();
      plan.settings.push_back(std::move(setting));
    }
  }
  plan.parameter_keys.assign(keys.begin(), keys.end());
  return plan;
}

std::vector<std::size_t> select_runs(const StudyPlan& plan, const std::vector<std::string>& names) {
  std::set<std::size_t> chosen;
  for (const std::string& name : names) {
    bool found = false;
    for (std::size_t i = 0; i < plan.runs.size(); ++i) {
      const PlannedRun& r = plan.runs[i];
      bool match = r.name == name;
      for (const auto& a : r.aliases) match = match || a == name;
      if (match) chosen.insert(i);
      found = found || match;
    }
    for (const Setting& s : plan.settings) {
      bool match = s.name == name;
      for (const auto& a : s.aliases) match = match || a == name;
      if (match) chosen.insert(s.runs.begin(), s.runs.end());
      found = found || match;
    }
    if (!found) {
      std::string list;
      for (const Setting& s : plan.settings) list += (list.empty() ? "" : ", ") + s.name;
      throw InputError("--only", "study error: --only '" + name +
                                     "': not a run, member or setting of this study (settings: " + list + ")");
    }
  }
  return {chosen.begin(), chosen.end()};
}

std::string plan_runs_fingerprint(const StudyPlan& plan) {
  std::string names;
  for (const PlannedRun& r : plan.runs) names += r.name + "\n";
  return fingerprint_of(names);
}

}  // namespace granmix::study
