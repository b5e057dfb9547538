// Marker files (see marker.hpp).
#include "study/marker.hpp"

#include "study/run_claim.hpp"

#include <io/io_error.hpp>

#include <filesystem>
#include <fstream>
#include <iomanip>

namespace granmix::study {

std::optional<Marker> read_marker(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  Marker m;
  std::string line;
  while (std::getline(in, line)) {
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string k = line.substr(0, eq), v = line.substr(eq + 1);
    try {
      if (k == "fingerprint") m.fingerprint = v;
      if (k == "bed") m.bed = v;
      if (k == "start") m.start = v;
      if (k == "wall_seconds") m.wall_seconds = std::stod(v);
      if (k == "exit_status") m.exit_status = std::stoi(v);
      if (k == "resumed") m.resumed = v;
      if (k == "stem") m.stem = v;
    } catch (const std::exception&) {
      return std::nullopt;  // a damaged marker: what it marks is redone
    }
  }
  return m;
}

void write_marker(const std::string& path, const Marker& m) {
  const std::string tmp = path + "." + attempt_id() + ".tmp";
  {
    std::ofstream out(tmp);
    out << "fingerprint=" << m.fingerprint << "\n";
    if (!m.bed.empty()) out << "bed=" << m.bed << "\n";
    if (!m.start.empty()) out << "start=" << m.start << "\n";
    out << "wall_seconds=" << std::setprecision(6) << m.wall_seconds << "\n"
        << "exit_status=" << m.exit_status << "\n";
    if (!m.resumed.empty()) out << "resumed=" << m.resumed << "\n";
    if (!m.stem.empty()) out << "stem=" << m.stem << "\n";
    if (!out) throw IoError(tmp, "cannot write " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace granmix::study
