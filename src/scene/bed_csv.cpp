// CSV beds: x,y,z,vx,vy,vz,wx,wy,wz,r per particle, one header line.
#include "bed.hpp"
#include "bed_check.hpp"
#include "input_error.hpp"
#include "number_text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <numeric>

namespace granmix {

namespace {

const std::array<const char*, 10> kColumns = {"x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz", "r"};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const auto comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

class CsvError {
 public:
  explicit CsvError(const std::string& path) : path_(path) {}
  [[noreturn]] void operator()(long line, const std::string& what) const {
    std::string msg = "scene error: particles.file = " + scene_detail::quote(path_) + ": ";
    if (line > 0) msg += "line " + std::to_string(line) + ": ";
    throw InputError("particles.file", msg + what);
  }

 private:
  std::string path_;
};

}  // namespace

HostParticles read_bed_csv(const std::string& path, const Scene& s) {
  const CsvError fail(path);
  std::ifstream in(path);
  if (!in) fail(0, "cannot open the file");

  std::string line;
  long line_no = 0;
  // Header: every expected column exactly once, in any order.
  std::array<int, kColumns.size()> where{};
  where.fill(-1);
  std::size_t width = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    const auto names = split(line);
    width = names.size();
    for (std::size_t c = 0; c < names.size(); ++c) {
      const auto it = std::find(kColumns.begin(), kColumns.end(), names[c]);
      if (it == kColumns.end())
        fail(line_no, "unknown column '" + names[c] + "' in the header (expected x,y,z,vx,vy,vz,wx,wy,wz,r)");
      int& slot = where[static_cast<std::size_t>(it - kColumns.begin())];
      if (slot >= 0) fail(line_no, "column '" + names[c] + "' appears twice in the header");
      slot = static_cast<int>(c);
    }
    for (std::size_t k = 0; k < kColumns.size(); ++k)
      if (where[k] < 0) fail(line_no, std::string("missing column '") + kColumns[k] + "' in the header");
    break;
  }
  if (width == 0) fail(0, "empty file (expected the header x,y,z,vx,vy,vz,wx,wy,wz,r)");

  std::vector<std::array<double, kColumns.size()>> rows;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    // The same bound as particles.count, before the rows take the memory.
    if (rows.size() >= 1'000'000) fail(line_no, "more than 1000000 particles (the limit of particles.count)");
    const auto cells = split(line);
    if (cells.size() != width)
      fail(line_no, "expected " + std::to_string(width) + " values, found " + std::to_string(cells.size()));
    std::array<double, kColumns.size()> row{};
    for (std::size_t k = 0; k < kColumns.size(); ++k) {
      const std::string& cell = cells[static_cast<std::size_t>(where[k])];
      double v = 0;
      const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      if (cell.empty() || r.ec != std::errc() || r.ptr != cell.data() + cell.size() || !std::isfinite(v))
        fail(line_no, std::string("column ") + kColumns[k] + ": '" + cell + "' is not a finite number");
      row[k] = v;
    }
    const double radius = row[9];
    if (!(radius > 0)) fail(line_no, "radius r = " + scene_detail::format_double(radius) + " must be > 0");
    const CentreProblem where = check_centre(s, row.data(), true);
    if (where.kind == CentreProblem::outside_box) {
      const int a = where.where;
      fail(line_no, std::string("centre ") + kColumns[a] + " = " + scene_detail::format_double(row[a]) +
                        " is outside the domain [" + scene_detail::format_double(s.domain.min[a]) + ", " +
                        scene_detail::format_double(s.domain.max[a]) + "]");
    }
    if (where.kind == CentreProblem::inside_bar)
      fail(line_no, "the centre lies inside the stirrer bar at its start position");
    rows.push_back(row);
    if (rows.size() > 10'000'000) fail(line_no, "more than 10000000 particles");
  }
  if (rows.empty()) fail(0, "no particles after the header");

  HostParticles p(static_cast<int>(rows.size()));
  for (int i = 0; i < p.size(); ++i) {
    const auto& row = rows[static_cast<std::size_t>(i)];
    for (int a = 0; a < 3; ++a) {
      p.x(i, a) = row[a];
      p.v(i, a) = row[3 + a];
      p.w(i, a) = row[6 + a];
    }
    p.radius(i) = row[9];
    p.gid(i) = i;
  }
  set_sphere_properties(p, s.material.density);
  return p;
}

void write_bed_csv(const std::string& path, const HostParticles& p) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("granmix: cannot write bed file '" + path + "'");
  // gid order, so that reading the file back gives every particle its gid again.
  std::vector<int> order(static_cast<std::size_t>(p.size()));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return p.gid(a) < p.gid(b); });
  auto put = [&out](double v, char end) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.write(buf, r.ptr - buf);
    out.put(end);
  };
  out << "x,y,z,vx,vy,vz,wx,wy,wz,r\n";
  for (const int i : order) {
    for (int a = 0; a < 3; ++a) put(p.x(i, a), ',');
    for (int a = 0; a < 3; ++a) put(p.v(i, a), ',');
    for (int a = 0; a < 3; ++a) put(p.w(i, a), ',');
    put(p.radius(i), '\n');
  }
  if (!out.flush()) throw std::runtime_error("granmix: error while writing bed file '" + path + "'");
}

}  // namespace granmix
