// A study folder (see study_folder.hpp).
#include "study/study_folder.hpp"

#include "study/fingerprint.hpp"

#include <io/checkpoint.hpp>
#include <io/io_error.hpp>
#include <io/reader.hpp>
#include <io/summary.hpp>
#include <scene/input_error.hpp>

#include <filesystem>

namespace granmix::study {

namespace fs = std::filesystem;

namespace {
bool has_p_b(const std::string& file) {
  std::error_code ec;
  return fs::is_regular_file(file, ec) && read_summary(file, {"P_B"}).has_value();
}
}  // namespace

std::string settled_state_fingerprint(const std::string& bed_file) {
  const Snapshot s = read_last_snapshot(bed_file);
  std::string seed = "settled bed";
  std::string h = fingerprint_of(s.x.data(), s.x.size() * sizeof(double), seed);
  h = fingerprint_of(s.v.data(), s.v.size() * sizeof(double), h);
  h = fingerprint_of(s.w.data(), s.w.size() * sizeof(double), h);
  h = fingerprint_of(s.r.data(), s.r.size() * sizeof(double), h);
  return fingerprint_of(s.id.data(), s.id.size() * sizeof(s.id[0]), h);
}

std::string StudyFolder::work_dir(const std::string& name, const RunClaim& claim) const {
  return dir_ + "/.partial/" + name + "/" +
         (claim.state() == RunClaim::State::held ? std::string("run") : attempt_id());
}

bool StudyFolder::records_scene(const std::string& file, const std::string& planned) const {
  try {
    return canonical_scene_text(read_root_string_attribute(file, "scene"), file + ":/scene") == planned;
  } catch (const IoError&) {
    return false;
  } catch (const InputError&) {
    return false;  // a scene today's granmix does not read: not this plan's
  }
}

std::optional<std::string> StudyFolder::bed_fingerprint() const {
  const auto m = read_marker(bed_marker());
  if (!m || m->fingerprint.empty() || !records_scene(bed(), plan_.bed_scene_toml)) return std::nullopt;
  try {
    if (count_snapshots(bed()) < 1 || read_checkpoint_header(bed_checkpoint()).step != 0) return std::nullopt;
  } catch (const IoError&) {
    return std::nullopt;
  }
  return m->fingerprint;
}

std::string StudyFolder::result_file(std::size_t run) const {
  std::error_code ec;
  return fs::is_regular_file(results(run), ec) ? results(run) : output(run);
}

std::optional<Marker> StudyFolder::finished(std::size_t run) const {
  const auto m = read_marker(done_marker(run));
  if (!m || m->exit_status != 0) return std::nullopt;
  const PlannedRun& r = plan_.runs[run];
  if (r.continues) {
    const auto base = finished(*r.continues);
    if (!base || m->start != "continues " + base->fingerprint) return std::nullopt;
  } else {
    const auto bed = read_marker(bed_marker());  // the bed's marker, even where bed.h5 is not kept
    if (!bed || m->bed != bed->fingerprint || m->start != "bed") return std::nullopt;
  }
  const std::string file = result_file(run);
  if (!has_p_b(file) || !records_scene(file, r.scene_toml)) return std::nullopt;
  return m;
}

std::optional<Marker> StudyFolder::failed(std::size_t run) const {
  const auto m = read_marker(failed_marker(run));
  if (m && m->exit_status != 0) return m;
  return std::nullopt;
}

void StudyFolder::clear_work(const std::string& name, const RunClaim& claim) const {
  if (claim.state() == RunClaim::State::held) fs::remove_all(dir_ + "/.partial/" + name);
  fs::remove_all(work_dir(name, claim));
  fs::create_directories(work_dir(name, claim));
}

void StudyFolder::remove_work(const std::string& name, const RunClaim& claim) const {
  fs::remove_all(claim.state() == RunClaim::State::held ? dir_ + "/.partial/" + name : work_dir(name, claim));
  std::error_code ec;
  fs::remove(dir_ + "/.partial", ec);  // only when empty
}

}  // namespace granmix::study
