// The Slurm script of a study (see slurm_script.hpp).
#include "study/slurm_script.hpp"

#include "study/unfinished_report.hpp"

#include <filesystem>
#include <sstream>

namespace granmix::study {

namespace {

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string shell_words(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + shell_quote(w);
  return out;
}

}  // namespace

std::string slurm_script(const StudyPlan& plan, const StudyOptions& options) {
  const std::string name = plan.spec.name;
  const SlurmSettings& site = plan.spec.slurm;
  const std::size_t n = plan.runs.size();
  const int threads = options.threads_per_job;
  // Every job runs `granmix study` on the same study with the same --set (the fingerprints
  // depend on them).
  std::vector<std::string> study_args{
      "study", std::filesystem::absolute(options.study_file).lexically_normal().string(), "-o", plan.out_dir};
  for (const auto& o : options.overrides) study_args.insert(study_args.end(), {"--set", o});
  if (options.retry_failed) study_args.push_back("--retry-failed");  // the submit step and the tasks alike
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Slurm jobs of the granmix study '" << name << "' (" << plan.spec.file << "), written by\n"
    << "# `granmix study --emit-slurm`. Output folder: " << plan.out_dir << "\n"
    << "#\n"
    << "#   bash THIS_FILE   (or: sbatch THIS_FILE, a short job that does the same)\n"
    << "#       submits what is left to do: the settle job if the bed is not settled, an array of\n"
    << "#       the runs not finished (afterok on the settle), an array of the continuations not\n"
    << "#       finished (afterany on the first), and a collect job after them (afterany) that\n"
    << "#       writes summary.csv and the figures and names the failed runs.\n"
    << "#       After a failure or a time limit, run it again: only the unfinished runs are\n"
    << "#       submitted, and a run stopped by its time limit resumes from its checkpoint (Slurm\n"
    << "#       sends SIGTERM " << site.signal_seconds << " s before the limit: --signal below).\n"
    << "#   bash THIS_FILE settle | task | collect\n"
    << "#       one job's work, here (task: the run of $SLURM_ARRAY_TASK_ID)\n"
    << "#\n"
    << "# Logs: OUT/logs/NAME.log (each granmix run), OUT/logs/slurm/ (the jobs). Array tasks:\n";
  for (std::size_t i = 0; i < n; ++i) {
    s << "#   " << i << " " << plan.runs[i].name;
    if (!plan.runs[i].aliases.empty()) {
      s << " (also:";
      for (const auto& a : plan.runs[i].aliases) s << " " << a;
      s << ")";
    }
    s << "\n";
  }
  s << "#SBATCH --job-name=granmix-" << name << "\n";
  if (!site.time.empty()) s << "#SBATCH --time=" << site.time << "\n";
  if (!site.memory.empty()) s << "#SBATCH --mem=" << site.memory << "\n";
  if (!site.partition.empty()) s << "#SBATCH --partition=" << site.partition << "\n";
  if (!site.account.empty()) s << "#SBATCH --account=" << site.account << "\n";
  // B: to the batch shell, which is granmix itself (each job execs it): it forwards the signal
  // to its runs, which write a checkpoint and stop.
  s << "#SBATCH --signal=B:TERM@" << site.signal_seconds << "\n";
  if (!site.setup.empty()) {
    s << "\n# Site setup ([slurm] setup), before `set -u`: module scripts read unset variables.\n";
    for (const auto& line : site.setup) s << line << "\n";
  }
  s << "\nset -euo pipefail\n\n"
    << "GRANMIX=" << shell_quote(plan.granmix) << "\n"
    << "OUT=" << shell_quote(plan.out_dir) << "\n"
    << "THREADS=\"${SLURM_CPUS_PER_TASK:-" << threads << "}\"\n"
    << "SCRIPT=$(readlink -f -- \"$0\")  # what jobs are submitted from (under Slurm: the job's copy of this file)\n"
    << "THIS_FILE=" << shell_quote(std::filesystem::absolute(options.emit_slurm).lexically_normal().string())
    << "  # for messages\n\n"
    << "study() { \"$GRANMIX\" " << shell_words(study_args) << " \"$@\"; }\n"
    << "# A job's own work: granmix in place of this shell, so that Slurm's signal reaches it.\n"
    << "exec_study() { exec \"$GRANMIX\" " << shell_words(study_args) << " \"$@\"; }\n\n"
    << "# A compute node may lack the libraries of the login node (Kokkos, HDF5): say so first.\n"
    << "check_granmix() {\n"
    << "  if ! \"$GRANMIX\" --version > /dev/null 2>&1; then\n"
    << "    echo \"granmix does not start on $(hostname): $GRANMIX --version says:\" >&2\n"
    << "    \"$GRANMIX\" --version >&2 || true\n"
    << "    echo \"(its libraries must be found there: LD_LIBRARY_PATH or [slurm] setup lines)\" >&2\n"
    << "    exit 1\n"
    << "  fi\n"
    << "}\n\n"
    << "# sbatch --parsable prints JOBID or JOBID;CLUSTER.\n"
    << "submit_job() { local id; id=$(sbatch --parsable \"$@\"); echo \"${id%%;*}\"; }\n\n"
    << "submit() {\n"
    << "  check_granmix\n"
    << "  mkdir -p \"$OUT/logs/slurm\"  # before any job: Slurm cannot start a job whose log folder is missing\n"
    << "  local todo bed tasks continuations plan settle_job='' array_job='' continue_job='' collect_job after=()\n"
    << "  todo=$(study --print-unfinished)\n"
    << unfinished_report_reader() << "  if [[ $plan != \"runs " << plan_runs_fingerprint(plan) << "\" ]]; then\n"
    << "    echo \"the study's runs changed since $THIS_FILE was written (its array indices would name other runs):\" "
       ">&2\n"
    << "    echo \"write it again: granmix study ... --emit-slurm $THIS_FILE\" >&2\n"
    << "    exit 2\n"
    << "  fi\n"
    << "  if [[ $bed == settle ]]; then\n"
    << "    settle_job=$(submit_job --job-name=granmix-" << name << "-settle --cpus-per-task=" << threads
    << " --output=\"$OUT/logs/slurm/settle-%j.log\" \"$SCRIPT\" settle)\n"
    << "    after=(\"--dependency=afterok:$settle_job\" --kill-on-invalid-dep=yes)\n"
    << "    echo \"settle job $settle_job: the bed\"\n"
    << "  fi\n"
    << "  if [[ -n $tasks ]]; then\n"
    << "    array_job=$(submit_job --job-name=granmix-" << name << " --array=\"$tasks\" --cpus-per-task=" << threads
    << " ${after[@]+\"${after[@]}\"} --output=\"$OUT/logs/slurm/task-%A_%a.log\" \"$SCRIPT\" task)\n"
    << "    echo \"array job $array_job: tasks $tasks of 0-" << (n - 1)
    << " (the runs not finished; listed at the top of $THIS_FILE)\"\n"
    << "    after=(\"--dependency=afterany:$array_job\")\n"
    << "  elif [[ -n $settle_job ]]; then\n"
    << "    after=(\"--dependency=afterany:$settle_job\")\n"
    << "  fi\n"
    << "  if [[ -n $continuations ]]; then\n"
    << "    continue_job=$(submit_job --job-name=granmix-" << name
    << "-continue --array=\"$continuations\" --cpus-per-task=" << threads
    << " ${after[@]+\"${after[@]}\"} --output=\"$OUT/logs/slurm/task-%A_%a.log\" \"$SCRIPT\" task)\n"
    << "    echo \"array job $continue_job: tasks $continuations (continuations of runs; after the runs)\"\n"
    << "    after=(\"--dependency=afterany:$continue_job\")\n"
    << "  fi\n"
    << "  if [[ -z $tasks && -z $continuations ]]; then echo \"every run is finished: nothing to run\"; fi\n"
    << "  collect_job=$(submit_job --job-name=granmix-" << name << "-collect --cpus-per-task=1"
    << " ${after[@]+\"${after[@]}\"} --output=\"$OUT/logs/slurm/collect-%j.log\" \"$SCRIPT\" collect)\n"
    << "  echo \"collect job $collect_job: summary.csv and figures in $OUT, failed runs in "
       "$OUT/logs/slurm/collect-$collect_job.log\"\n"
    << "  local jobs=${settle_job:+$settle_job,}${array_job:+$array_job,}${continue_job:+$continue_job,}$collect_job\n"
    << "  echo \"check: squeue -j $jobs    afterwards: sacct -j $jobs\"\n"
    << "  echo \"after a failure: fix it, then run this again (bash $THIS_FILE): only unfinished runs are submitted\"\n"
    << "}\n\n"
    << "task() {\n"
    << "  local name\n"
    << "  case \"${SLURM_ARRAY_TASK_ID:?task: SLURM_ARRAY_TASK_ID is not set}\" in\n";
  for (std::size_t i = 0; i < n; ++i) s << "    " << i << ") name=" << shell_quote(plan.runs[i].name) << " ;;\n";
  s << "    *) echo \"no run for array task $SLURM_ARRAY_TASK_ID (0-" << (n - 1) << ")\" >&2; exit 2 ;;\n"
    << "  esac\n"
    << "  check_granmix\n"
    << "  exec_study --only \"$name\" --threads-per-job \"$THREADS\"\n"
    << "}\n\n"
    << "case \"${1:-}\" in\n"
    << "  settle) check_granmix; exec_study --settle-only --threads-per-job \"$THREADS\" ;;\n"
    << "  task) task ;;\n"
    << "  collect) check_granmix; exec_study --collect-only" << (options.no_figures ? " --no-figures" : "") << " ;;\n"
    << "  '') if [[ -n \"${SLURM_ARRAY_TASK_ID:-}\" ]]; then task; else submit; fi ;;\n"
    << "  *) echo \"usage: bash $0 [settle|task|collect]\" >&2; exit 2 ;;\n"
    << "esac\n";
  return s.str();
}

}  // namespace granmix::study
