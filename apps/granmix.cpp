// granmix: the command-line program. Parses the command line (CLI11) and maps failures to
// exit codes; the work is in src/driver.
//   0    success
//   2    bad input: command line, scene (InputError), --initial file, --restart checkpoint,
//        the file given to analyze
//   3    the stability guard tripped (EngineError): diagnostic on stderr, output flushed to its
//        last row, the last good state saved as the checkpoint
//   1    anything else: output or checkpoint file (IoError), other errors
//   130  run stopped by SIGINT, 143 by SIGTERM (128 + signal): a checkpoint was written
#include <granmix/guard.hpp>

#include <driver/backend.hpp>
#include <driver/exit_status.hpp>
#include <driver/run_analysis.hpp>
#include <driver/run_job.hpp>
#include <io/io_error.hpp>
#include <scene/input_error.hpp>
#include <scene/scene.hpp>
#include <study/plot_script.hpp>
#include <study/study_job.hpp>

#include <CLI/CLI.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

namespace {

int info(int threads) {
  granmix::KokkosSession session(granmix::default_backend(), threads);
  granmix::print_info(std::cout);
  return granmix::kExitOk;
}

//! `granmix run`: its options fill o.
CLI::App* add_run_command(CLI::App& app, granmix::RunOptions& o) {
  CLI::App* run = app.add_subcommand("run", "Run a scene: settle the bed, then stir it, writing an HDF5 file");
  run->add_option("scene", o.scene_file, "Scene file (TOML); none: the built-in paper scene");
  run->add_option("--set", o.overrides, "Override a scene key, e.g. --set time.duration=5 (repeatable)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false)
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  run->add_option("--initial", o.initial_file, "Start from the last snapshot of this granmix .h5 file (no settling)");
  run->add_option(
         "--initial-checkpoint", o.initial_checkpoint,
         "Start a new run at t = 0 from this checkpoint's state with its contact history (the bed a "
         "--settle-only run leaves in <stem>.checkpoint.h5); re-settles first, for at most time.resettle, when "
         "the scene changes the forces on the bed at rest")
      ->type_name("CKPT")
      ->excludes(run->get_option("--initial"));
  run->add_option("-o,--output", o.output_file, "Output file (replaces output.file)")
      ->check([](const std::string& path) { return path.empty() ? std::string("must not be empty") : std::string(); });
  run->add_option("--threads", o.threads, "OpenMP threads (default: Kokkos's, i.e. OMP_NUM_THREADS or all cores)")
      ->check(CLI::Range(1, 4096));
  run->add_option("--backend", o.backend, "Kokkos backend (default: cuda in a CUDA build, else openmp when built in)")
      ->check(CLI::IsMember({"serial", "openmp", "cuda"}));
  // disable_flag_override: a flag takes no value (CLI11 would read --quiet=5 as "on").
  run->add_flag("--settle-only", o.settle_only,
                "Only settle: write the t = 0 snapshot and row, then stop (the same as --set time.duration=0)")
      ->disable_flag_override();
  run->add_flag("-q,--quiet", o.quiet, "No progress lines")->disable_flag_override();
  CLI::Option* restart_opt =
      run->add_option("--restart", o.restart_file,
                      "Continue the run of this checkpoint (<output stem>.checkpoint.h5) up to time.duration "
                      "(--set time.duration=T to go further); without -o it continues the output beside it")
          ->type_name("CKPT");
  restart_opt->excludes(run->get_option("scene"))
      ->excludes(run->get_option("--initial"))
      ->excludes(run->get_option("--initial-checkpoint"))
      ->excludes(run->get_option("--settle-only"));
  run->footer(
      "Settling (time.settle > 0, not with --initial): bar at rest until the kinetic energy stays below\n"
      "1e-6 * total mass * |g| * largest radius at two checks 0.01 s apart, or time.settle is over; then\n"
      "t = 0 is the settled bed (snapshot 000000). Intervals are rounded to whole steps of dt, snapshots\n"
      "to whole timeseries rows. A checkpoint <output stem>.checkpoint.h5 is written every\n"
      "output.checkpoint_interval (whole rows), at the end and on SIGINT/SIGTERM (then the run stops\n"
      "between two rows, flushes the output and exits with 130/143). Exit codes: 0 success, 2 bad\n"
      "input (command line, scene, --initial file, --restart checkpoint, a time step refused by\n"
      "time.dt_check), 3 the stability guard tripped ([guard]: overlap, speed, energy jump, particle\n"
      "out of the domain, NaN; the output holds the rows before the trip and the checkpoint the last\n"
      "good state), 1 other failures (output or checkpoint file), 130/143 stopped by SIGINT/SIGTERM.");
  return run;
}

//! `granmix analyze`'s options as given; given() applies those that were.
struct AnalyzeCommand {
  granmix::AnalyzeOptions options;
  std::vector<double> window;
  double rv = 0, exclude_stroke_ends = 0;
  CLI::Option *window_opt = nullptr, *rv_opt = nullptr, *exclude_opt = nullptr;
  //! Per granmix::mixing_index_options(), in its order: the value typed and its option.
  std::vector<std::string> mixing_index_values = std::vector<std::string>(granmix::mixing_index_options().size());
  std::vector<CLI::Option*> mixing_index_opts = std::vector<CLI::Option*>(granmix::mixing_index_options().size());

  granmix::AnalyzeOptions given() const {
    granmix::AnalyzeOptions o = options;
    if (*window_opt) o.window = std::array<double, 2>{window[0], window[1]};
    if (*rv_opt) o.rv = rv;
    if (*exclude_opt) o.exclude_stroke_ends = exclude_stroke_ends;
    for (std::size_t k = 0; k < mixing_index_opts.size(); ++k)
      if (*mixing_index_opts[k])
        o.mixing_index_values.emplace_back(&granmix::mixing_index_options()[k], mixing_index_values[k]);
    return o;
  }
};

CLI::App* add_analyze_command(CLI::App& app, AnalyzeCommand& c) {
  CLI::App* analyze = app.add_subcommand(
      "analyze",
      "Mixing and segregation of a granmix output file: Pi, <Y>, H_PB and the mixing indices (Lacey, "
      "NNM, Doucet) per snapshot and P_B; "
      "stores /analysis and /summary in the file");
  analyze->add_option("file", c.options.file, "granmix output file (.h5)")->required();
  c.window_opt = analyze->add_option("--window", c.window, "P_B time window [s] (default: the scene's analysis.window)")
                     ->type_name("T1 T2")
                     ->expected(2);
  c.rv_opt =
      analyze->add_option("--rv", c.rv, "Averaging radius R_V [m] (default: the scene's analysis.rv)")->type_name("R");
  c.exclude_opt =
      analyze
          ->add_option("--exclude-stroke-ends", c.exclude_stroke_ends,
                       "Also P_B from the /timeseries rows with [t_k - H, t_k + H] left out around each stroke end "
                       "t_k = k period / 2 of the bar's schedule, beside the full P_B; H in [0, period / 4) "
                       "(default: the scene's analysis.exclude_stroke_ends; 0 there: not computed)")
          ->type_name("H");
  // The mixing indices' keys: their ranges are the scene keys' (apps/scenes/README.md, [analysis]).
  std::string index_options;
  for (std::size_t k = 0; k < c.mixing_index_opts.size(); ++k) {
    const granmix::MixingIndexOption& m = granmix::mixing_index_options()[k];
    const std::string name = granmix::option_name(m);
    c.mixing_index_opts[k] = analyze->add_option(name, c.mixing_index_values[k], m.help)->type_name(m.type_name);
    if (m.index_switch) index_options += (index_options.empty() ? "" : ", ") + name;
  }
  analyze->footer(
      "The run's own P_B (from its /timeseries rows, written at the end of the run) stays in /summary; the P_B\n"
      "recomputed from the snapshots goes beside it as P_B_snapshots, ..., and P_B without the stroke ends as\n"
      "P_B_without_stroke_ends, ... (README.md, \"Layout of the output file\").\nA mixing-index option (" +
      index_options +
      ") also computes its index where the run had it off.\n"
      "Exit codes: 0 success, 2 unreadable file or bad option, 1 the results cannot be written.");
  return analyze;
}

CLI::App* add_info_command(CLI::App& app, int& threads) {
  CLI::App* info_cmd = app.add_subcommand("info", "Versions, Kokkos backends and thread count");
  info_cmd->add_option("--threads", threads, "OpenMP threads to start")->check(CLI::Range(1, 4096));
  return info_cmd;
}

struct PlotCommand {
  std::vector<std::string> files;
  std::string dir;
  std::vector<double> times;
};

CLI::App* add_plot_command(CLI::App& app, PlotCommand& c) {
  CLI::App* plot = app.add_subcommand(
      "plot",
      "Figures of granmix output files (apps/scripts/plot.py): pi.png, Y.png, mixing.png, particles_<stem>.png");
  plot->add_option("files", c.files, "granmix output files (.h5)")->required();
  plot->add_option("-o,--output", c.dir, "Folder for the PNGs (created)")->required();
  plot->add_option("--times", c.times, "Times of the particle views [s] (nearest snapshot)")->expected(1, 64);
  plot->footer(
      "Needs /usr/bin/python3 with h5py, numpy, matplotlib ($GRANMIX_PYTHON, $GRANMIX_PLOT_SCRIPT change the paths). "
      "Exit codes: 0 success, 1 no Python/script or the script failed, 2 bad command line.");
  return plot;
}

CLI::App* add_study_command(CLI::App& app, granmix::study::StudyOptions& o) {
  CLI::App* study = app.add_subcommand(
      "study", "A study (apps/studies/README.md): settle one bed, run every case from it, summary.csv and figures");
  study->add_option("study_file", o.study_file, "Study file (TOML)")->required();
  study->add_option("-o,--output", o.out_dir, "Output folder (default: study_<name>)");
  study->add_option("--jobs", o.jobs, "Runs at a time (child processes)")->check(CLI::Range(1, 4096));
  study->add_option("--threads-per-job", o.threads_per_job, "OpenMP threads of each run")->check(CLI::Range(1, 4096));
  study
      ->add_option("--set", o.overrides,
                   "Override a scene key of the settle and every run, e.g. --set time.duration=10")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false)
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  study
      ->add_option("--emit-slurm", o.emit_slurm,
                   "Write a Slurm script instead of running (bash FILE or sbatch FILE: a settle job, an array of the "
                   "unfinished runs, a collect job)")
      ->type_name("FILE");
  study
      ->add_option(
          "--slurm", o.slurm,
          "A Slurm site setting of --emit-slurm, after the study file's [slurm]: time, memory, partition, account, "
          "setup (a shell line; repeatable), e.g. --slurm time=02:00:00")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false)
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  study->add_flag("--no-figures", o.no_figures, "Skip the plot script")->disable_flag_override();
  study->add_flag("--settle-only", o.settle_only, "Only settle the bed (the Slurm settle job)")
      ->disable_flag_override();
  study
      ->add_option("--only", o.only,
                   "Only this run, member (NAME_mK), alias or setting (all its members), from the settled bed; "
                   "repeatable (a Slurm array task)")
      ->type_name("NAME")
      ->allow_extra_args(false)
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  study
      ->add_flag("--collect-only", o.collect_only,
                 "Run nothing: summary.csv and the figures of the finished runs, and which runs are unfinished")
      ->disable_flag_override();
  study
      ->add_flag("--retry-failed", o.retry_failed,
                 "Run again the runs whose simulation failed (exit status 3, the guard): without it they stay "
                 "failed, since the same run fails the same way again")
      ->disable_flag_override();
  study
      ->add_flag("--print-unfinished", o.print_unfinished,
                 "Print 'settle' or 'settled', the array indices of the runs and of the continuations neither "
                 "finished nor running, 'runs HASH' of the run names (the Slurm script's submit step)")
      ->disable_flag_override();
  study->footer(
      "Exit codes: 0 every run finished (--only: those runs; --settle-only: the bed) and the figures were drawn, 1 a "
      "run, "
      "the bed or the figures failed or a run is unfinished (--collect-only), 2 bad study file or option, 130/143 "
      "stopped (run again to resume).");
  return study;
}

int main_or_throw(int argc, char** argv) {
  CLI::App app{"granmix: DEM simulation of a granular bed stirred by a moving bar"};
  app.set_version_flag("--version", granmix::granmix_version());
  app.require_subcommand(1);

  granmix::RunOptions run_options;
  AnalyzeCommand analyze_command;
  int info_threads = 0;
  PlotCommand plot_command;
  granmix::study::StudyOptions study_options;
  CLI::App* run = add_run_command(app, run_options);
  CLI::App* analyze = add_analyze_command(app, analyze_command);
  CLI::App* info_cmd = add_info_command(app, info_threads);
  CLI::App* plot = add_plot_command(app, plot_command);
  CLI::App* study = add_study_command(app, study_options);

  // CLI11 reports a mistyped command, or an option before any command, only as "a subcommand
  // is required"; name it instead.
  if (argc > 1 && argv[1][0] != '-' && !run->check_name(argv[1]) && !info_cmd->check_name(argv[1]) &&
      !analyze->check_name(argv[1]) && !plot->check_name(argv[1]) && !study->check_name(argv[1])) {
    std::cerr << "granmix: unknown command '" << argv[1]
              << "' (commands: run, analyze, plot, study, info; see granmix --help)\n";
    return granmix::kExitBadInput;
  }
  if (argc > 1 && argv[1][0] == '-') {
    const std::string first = argv[1];
    if (first != "-h" && first != "--help" && first != "--version") {
      std::cerr << "granmix: unknown option '" << first
                << "' before the command (commands: run, analyze, plot, study, info; see granmix --help)\n";
      return granmix::kExitBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    app.exit(e);                                     // prints the message and the --help hint
    return granmix::kExitBadInput;
  }
  if (*info_cmd) return info(info_threads);
  if (*plot) return granmix::study::plot_files(plot_command.files, plot_command.dir, plot_command.times);
  if (*study) return granmix::study::run_study(study_options, std::cout);
  if (*analyze) return granmix::analyze_job(analyze_command.given(), std::cout);
  return granmix::run_job(run_options);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return main_or_throw(argc, argv);
  } catch (const granmix::InputError& e) {
    std::cerr << "granmix: " << e.what() << "\n";
    return granmix::kExitBadInput;
  } catch (const granmix::IoError& e) {
    std::cerr << "granmix: output error: " << e.what() << "\n";
    return granmix::kExitError;
  } catch (const granmix::EngineError& e) {
    std::cerr << "granmix: the simulation failed: " << e.what() << "\n";
    return granmix::kExitSimulationFailed;
  } catch (const std::exception& e) {
    std::cerr << "granmix: error: " << e.what() << "\n";
    return granmix::kExitError;
  } catch (...) {
    std::cerr << "granmix: unknown error\n";
    return granmix::kExitError;
  }
}
