#pragma once
//! What a study will run: the study file expanded into settings and their ensemble members,
//! every scene resolved and checked before any work.
//!
//! A setting is one [[run]] or one value (combination) of a [[sweep]]. With members = N > 1
//! ([study], or the [[run]]'s / [[sweep]]'s own), it runs as N members NAME_m1 .. NAME_mN, the
//! ensemble members ensemble.member = 1..N of the scene's [ensemble] perturbation (which must be
//! on: ensemble.velocity_perturbation > 0); with N = 1 it is one run NAME, unperturbed. Each
//! member is a run of its own: its own output, claim, markers and Slurm task.
//!
//! Duplicates: a member whose resolved scene equals an earlier one (the mu = 0.5 base run of
//! every sweep) runs once, under the first name; the others are aliases. A setting whose members
//! are all another's is an alias of that setting.
//!
//! Identity: a run's fingerprint hashes its resolved scene (output.file left out), the bed's
//! fingerprint and how it starts (from the bed, or as the continuation of its base's
//! fingerprint), so thread counts and folders do not matter but any physics change does. A
//! finished run counts as finished while today's granmix reads its recorded scene as the
//! planned one (study_folder.hpp): a newer granmix with new keys at their defaults does not
//! redo a study.
#include "study/study_file.hpp"
#include "study/study_options.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace granmix::study {

//! One distinct run (one member) as the study will execute it.
struct PlannedRun {
  std::string name;                             //!< the member's: the setting's, with _mK when it has members
  std::string setting;                          //!< the setting it is a member of (the first, for a shared one)
  int member = 0;                               //!< its ensemble.member (0: a setting of one run, unperturbed)
  std::vector<std::string> aliases;             //!< other names with the identical scene
  std::vector<std::string> run_args;            //!< after "granmix run": scene file and --set options
  std::string scene_toml;                       //!< the resolved scene (output.file left out)
  std::string start;                            //!< "bed", or "continues <base>" (the base's name)
  std::optional<std::size_t> continues;         //!< the base run's index (a continuation)
  std::vector<std::string> continue_overrides;  //!< a continuation's --set for its restart
};

//! A setting: the members whose statistics summary.csv's setting rows give.
struct Setting {
  std::string name;
  std::vector<std::string> aliases;  //!< settings with the same members
  std::vector<std::size_t> runs;     //!< its members' indices into StudyPlan::runs, member order
};

struct StudyPlan {
  StudySpec spec;
  std::string out_dir;  //!< absolute
  std::string granmix;  //!< this binary (absolute)
  std::vector<std::string> settle_args;
  std::string bed_scene_toml;               //!< the settle's resolved scene (output.file left out)
  std::vector<PlannedRun> runs;             //!< distinct runs, in study order (a base before its continuations)
  std::vector<Setting> settings;            //!< in study order
  std::vector<std::string> parameter_keys;  //!< every scene key some run overrides (CSV columns)
  bool ensembles = false;                   //!< some setting has more than one member
};

//! Everything checked before any work: the options, the study file, the scene and every run's
//! overrides (InputError naming the key). No files are written.
StudyPlan plan_study(const StudyOptions& options);

//! A run's fingerprint for a bed's fingerprint (see above; the base's for a continuation).
std::string run_fingerprint(const StudyPlan& plan, const PlannedRun& run, const std::string& bed_fingerprint);

//! The resolved scene text without output.file, as plans compare it.
std::string canonical_scene_text(const std::string& resolved_scene_toml, const std::string& origin);

//! The runs that --only's names select, in study order (a setting: all its members); InputError
//! naming the runs when a name is none of this study's.
std::vector<std::size_t> select_runs(const StudyPlan& plan, const std::vector<std::string>& names);

//! A hash of the distinct runs' names in order: what the Slurm script's array indices mean.
std::string plan_runs_fingerprint(const StudyPlan& plan);

}  // namespace granmix::study
