#pragma once
//! The study file (TOML, format in apps/studies/README.md): a base scene with overrides, the
//! settle, a list of runs, the Slurm site settings (explicit [[run]] tables and [[sweep]] tables that expand to one run
//! per value, or per combination of values), and the figures to draw. Parsing checks every key
//! (unknown key, wrong type, empty or repeated run name): InputError naming the key, which the
//! CLI turns into exit code 2.
#include "study/slurm_settings.hpp"

#include <string>
#include <vector>

namespace granmix::study {

//! One scene override, kept as the text `granmix run --set` takes: key=value (value in TOML).
struct Override {
  std::string key;    //!< "material.friction"
  std::string value;  //!< "0.2", "\"hertz\"", "[0.0, 100.0]"
  std::string text() const { return key + "=" + value; }
};

struct RunSpec {
  std::string name;
  std::vector<Override> overrides;  //!< the run's own (after the study's base overrides)
  int members = 0;                  //!< its own [[run]]/[[sweep]] members (0: the study's)
  //! [[run]] continues = NAME: this run continues each member of the run NAME from its end
  //! checkpoint (granmix run --restart) to a later time.duration; overrides only the keys a
  //! restart may change (time.duration, output.checkpoint_interval, guard.*).
  std::string continues;
};

//! A figure request, passed on to the plot script (apps/scripts/plot.py --manifest).
struct FigureSpec {
  std::string name;                  //!< file stem of the PNG (and table) it writes
  std::string kind;                  //!< pi, Y, lacey, series, fit, particles, table
  std::string title;                 //!< optional
  std::vector<std::string> runs;     //!< run names (a duplicate's names work too)
  std::vector<std::string> columns;  //!< Y: which of small, large, all (default all three)
  std::string column;                //!< series: the /timeseries column drawn against t
  std::string x;                     //!< fit: the scene key on the x axis
  std::string row_key, column_key;   //!< table: scene keys of the rows and the columns
  std::vector<double> times;         //!< particles: times of the views [s]
};

struct StudySpec {
  std::string file;              //!< the study file (for messages)
  std::string name;              //!< [study] name (default: the file's stem)
  std::string scene_file;        //!< absolute path; empty: the built-in paper scene
  std::vector<Override> base;    //!< [study] set, then the CLI's --set
  std::vector<Override> settle;  //!< [settle] set: the settle only
  int members = 1;               //!< [study] members: each setting runs as this many ensemble members
  std::vector<RunSpec> runs;     //!< in file order, sweeps expanded, names unique
  std::vector<FigureSpec> figures;
  SlurmSettings slurm;  //!< [slurm]: the job header of --emit-slurm
};

//! Reads and checks a study file (InputError: unreadable, TOML syntax, a bad key). A relative
//! [study] scene is taken relative to the study file's folder.
StudySpec load_study_file(const std::string& path);
//! The same from text; folder resolves a relative scene path.
StudySpec parse_study(const std::string& text, const std::string& origin, const std::string& folder);

//! "key=value" of the command line (--set) as an Override; InputError when there is no '='.
Override parse_override_text(const std::string& text);

//! A run name from a sweep: the sweep's name and the values, with characters that do not
//! belong in a file name dropped ("mu" + 0.35 -> "mu_0.35", "law" + hertz, 0.5 -> "law_hertz_0.5").
std::string sweep_run_name(const std::string& sweep, const std::vector<std::string>& value_texts);

}  // namespace granmix::study
