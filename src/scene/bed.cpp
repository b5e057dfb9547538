// Generated beds: seeded radii and random non-overlapping insertion, bottom up.
#include "bed.hpp"
#include "input_error.hpp"
#include "number_text.hpp"

#include <granmix/float_index.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace granmix {

UpAxis up_axis(const std::array<double, 3>& gravity) {
  UpAxis up;
  double best = 0;
  for (int a = 0; a < 3; ++a) {
    if (std::fabs(gravity[a]) > best) {
      best = std::fabs(gravity[a]);
      up.axis = a;
      up.sign = gravity[a] < 0 ? 1 : -1;
    }
  }
  return up;
}

std::vector<double> draw_radii(const ParticlesSpec& p, std::mt19937_64& rng) {
  std::vector<double> r(static_cast<std::size_t>(p.count));
  const double lo = p.radius_min, hi = p.radius_max;
  for (double& x : r) {
    const double u = uniform01(rng);
    if (p.distribution == Distribution::uniform) {
      x = lo + (hi - lo) * u;
    } else {  // uniform in volume, i.e. in r^3
      x = std::cbrt(lo * lo * lo + (hi * hi * hi - lo * lo * lo) * u);
    }
    x = std::min(std::max(x, lo), hi);  // rounding must not leave the stated range
  }
  return r;
}

namespace {

constexpr double kGap = 0.01;   // clearance: 1% of the radii sum between particles, 1% of r to walls
constexpr int kAttempts = 100;  // random tries per particle before the insertion window moves up

//! Placement in a frame (a, b, h): a and b span the footprint, h is the height above the
//! domain's bottom face. A uniform grid of cells at least one largest clearance diameter wide
//! holds the placed particles; it grows upward as the bed does.
class Inserter {
 public:
  Inserter(const Scene& s, double rmax) : s_(s), up_(up_axis(s.gravity)) {
    ax_[0] = (up_.axis + 1) % 3;
    ax_[1] = (up_.axis + 2) % 3;
    edge_ = 2 * rmax * (1 + kGap);
    for (int i = 0; i < 2; ++i) {
      lo_[i] = s.domain.min[ax_[i]];
      len_[i] = s.domain.max[ax_[i]] - lo_[i];
      n_[i] = clamped_count(len_[i] / edge_, 1, std::numeric_limits<int>::max());
    }
    height_ = s.domain.max[up_.axis] - s.domain.min[up_.axis];
    top_closed_ = s.domain.walls[2 * up_.axis + (up_.sign > 0 ? 1 : 0)];
  }

  double box_height() const { return height_; }
  bool top_closed() const { return top_closed_; }
  double footprint(int i) const { return len_[i]; }
  double footprint_lo(int i) const { return lo_[i]; }

  std::array<double, 3> global(const std::array<double, 3>& p) const {
    std::array<double, 3> x{};
    x[ax_[0]] = p[0];
    x[ax_[1]] = p[1];
    x[up_.axis] = up_.sign > 0 ? s_.domain.min[up_.axis] + p[2] : s_.domain.max[up_.axis] - p[2];
    return x;
  }

  bool fits(const std::array<double, 3>& p, double r) const {
    if (s_.stirrer && p[2] - r < height_ && !clear_of_bar(global(p), r * (1 + kGap))) return false;
    const int c0 = cell(p[0], 0), c1 = cell(p[1], 1), ch = layer(p[2]);
    for (int l = std::max(0, ch - 1); l <= std::min(ch + 1, layers() - 1); ++l)
      for (int i = std::max(0, c0 - 1); i <= std::min(c0 + 1, n_[0] - 1); ++i)
        for (int j = std::max(0, c1 - 1); j <= std::min(c1 + 1, n_[1] - 1); ++j)
          for (const int k : cells_[index(l, i, j)]) {
            const double d0 = p[0] - pos_[k][0], d1 = p[1] - pos_[k][1], d2 = p[2] - pos_[k][2];
            const double min_d = (r + rad_[k]) * (1 + kGap);
            if (d0 * d0 + d1 * d1 + d2 * d2 < min_d * min_d) return false;
          }
    return true;
  }

  void add(const std::array<double, 3>& p, double r) {
    const int l = layer(p[2]);
    if (l >= layers()) cells_.resize(static_cast<std::size_t>(l + 1) * n_[0] * n_[1]);
    cells_[index(l, cell(p[0], 0), cell(p[1], 1))].push_back(static_cast<int>(pos_.size()));
    pos_.push_back(p);
    rad_.push_back(r);
  }

 private:
  bool clear_of_bar(const std::array<double, 3>& x, double clearance) const {
    const StirrerSpec& b = *s_.stirrer;
    const double lo[3] = {b.start[0], b.start[1], s_.domain.min[2]};
    const double hi[3] = {b.start[0] + b.size[0], b.start[1] + b.size[1], s_.domain.max[2]};
    double d2 = 0;
    for (int a = 0; a < 3; ++a) {
      const double q = std::min(std::max(x[a], lo[a]), hi[a]);
      d2 += (x[a] - q) * (x[a] - q);
    }
    return d2 >= clearance * clearance;
  }
  int cell(double c, int i) const { return clamped_cell((c - lo_[i]) / len_[i] * n_[i], n_[i]); }
  int layer(double h) const { return clamped_count(h / edge_, 0, std::numeric_limits<int>::max() - 1); }
  int layers() const { return static_cast<int>(cells_.size() / (static_cast<std::size_t>(n_[0]) * n_[1])); }
  std::size_t index(int l, int i, int j) const { return (static_cast<std::size_t>(l) * n_[0] + i) * n_[1] + j; }

  const Scene& s_;
  UpAxis up_;
  int ax_[2];
  double lo_[2], len_[2];
  int n_[2];
  double edge_, height_;
  bool top_closed_;
  std::vector<std::vector<int>> cells_;
  std::vector<std::array<double, 3>> pos_;
  std::vector<double> rad_;
};

[[noreturn]] void cannot_place(const std::string& key, const std::string& value, const std::string& why) {
  throw InputError(key, "scene error: " + key + " = " + value + ": " + why);
}

HostParticles generate_bed(const Scene& s) {
  const ParticlesSpec& spec = s.particles;
  std::mt19937_64 rng(spec.seed);
  const std::vector<double> radii = draw_radii(spec, rng);
  const double rmax = *std::max_element(radii.begin(), radii.end());
  Inserter ins(s, rmax);
  for (int i = 0; i < 2; ++i)
    if (ins.footprint(i) <= 2 * rmax * (1 + kGap))
      cannot_place("particles.radius_max", scene_detail::format_double(spec.radius_max),
                   "the largest particle plus its insertion clearance does not fit the domain's footprint");

  // A window two clearance diameters tall moves up half a diameter whenever a particle fails
  // kAttempts tries in it, so the box fills bottom-up at a loose random packing (solid
  // fraction about 0.25 for the paper's radii) and the remainder stacks into the column
  // above; draw order is kept, so sizes stay mixed along the height.
  const double window = 2 * 2 * rmax * (1 + kGap);
  double floor_h = 0;
  const auto n = static_cast<int>(radii.size());
  HostParticles out(n);
  for (int k = 0; k < n; ++k) {
    const double r = radii[k], c = r * (1 + kGap);
    std::array<double, 3> p{};
    for (bool placed = false; !placed;) {
      const double h_lo = std::max(c, floor_h);
      double h_hi = floor_h + window;
      if (ins.top_closed()) h_hi = std::min(h_hi, ins.box_height() - c);
      if (h_hi < h_lo) {
        std::ostringstream what;
        what << "only " << k << " particles fit loosely in the box with its top wall closed (domain.walls); "
             << "open the top wall so that the rest can be inserted in a column above the box, or use fewer/smaller "
                "particles";
        cannot_place("particles.count", std::to_string(spec.count), what.str());
      }
      for (int t = 0; t < kAttempts && !placed; ++t) {
        // Three draws per try, in this fixed order (sequenced statements, not one expression).
        const double u0 = uniform01(rng);
        const double u1 = uniform01(rng);
        const double u2 = uniform01(rng);
        p[0] = ins.footprint_lo(0) + c + (ins.footprint(0) - 2 * c) * u0;
        p[1] = ins.footprint_lo(1) + c + (ins.footprint(1) - 2 * c) * u1;
        p[2] = h_lo + (h_hi - h_lo) * u2;
        placed = ins.fits(p, r);
      }
      if (!placed) floor_h += 0.25 * window;
    }
    ins.add(p, r);
    const auto x = ins.global(p);
    for (int a = 0; a < 3; ++a) out.x(k, a) = x[a];
    out.radius(k) = r;
    out.gid(k) = k;
  }
  set_sphere_properties(out, s.material.density);
  return out;
}

}  // namespace

BedExtent measure_bed(const Scene& s, const HostParticles& p) {
  const UpAxis up = up_axis(s.gravity);
  const double lo = s.domain.min[up.axis], hi = s.domain.max[up.axis];
  BedExtent e;
  e.height = hi - lo;
  e.rmin = p.size() > 0 ? p.radius(0) : 0;
  for (int i = 0; i < p.size(); ++i) {
    const double r = p.radius(i);
    e.rmin = std::min(e.rmin, r);
    e.rmax = std::max(e.rmax, r);
    const double h = up.sign > 0 ? p.x(i, up.axis) - lo : hi - p.x(i, up.axis);
    e.height = std::max(e.height, h + r);
    e.vmax = std::max(e.vmax, std::sqrt(p.v(i, 0) * p.v(i, 0) + p.v(i, 1) * p.v(i, 1) + p.v(i, 2) * p.v(i, 2)));
  }
  return e;
}

void check_domain_scale(const Scene& s, double rmax) {
  const UpAxis up = up_axis(s.gravity);
  const double diameter = 2 * rmax;
  double floor_cells = 1;
  std::ostringstream extents;
  for (int a = 0; a < 3; ++a) {
    const double n = (s.domain.max[a] - s.domain.min[a]) / diameter;
    extents << (a ? ", " : "") << scene_detail::format_double(s.domain.max[a] - s.domain.min[a]);
    if (a != up.axis) floor_cells *= std::max(1.0, n);
    if (!(n <= kMaxDiametersPerAxis) || !(floor_cells <= kMaxFloorCells)) {
      std::ostringstream what;
      what << "scene error: domain.max = [" << scene_detail::format_double(s.domain.max[0]) << ", "
           << scene_detail::format_double(s.domain.max[1]) << ", " << scene_detail::format_double(s.domain.max[2])
           << "] (domain.min = [" << scene_detail::format_double(s.domain.min[0]) << ", "
           << scene_detail::format_double(s.domain.min[1]) << ", " << scene_detail::format_double(s.domain.min[2])
           << "], extents " << extents.str() << " m so far): the domain must span at most " << kMaxDiametersPerAxis
           << " largest particle diameters (2 r_max = " << scene_detail::format_double(diameter)
           << " m) per axis and its floor at most " << kMaxFloorCells << " diameters squared";
      throw InputError("domain.max", what.str());
    }
  }
}

PreparedBed make_initial_bed(const Scene& s) {
  PreparedBed bed;
  if (s.particles.file.empty()) check_domain_scale(s, s.particles.radius_max);
  bed.particles = s.particles.file.empty() ? generate_bed(s) : read_bed_csv(s.particles.file, s);
  if (!s.particles.file.empty() && bed.particles.size() > 0) {
    double rmax = 0;
    for (int i = 0; i < bed.particles.size(); ++i) rmax = std::max(rmax, bed.particles.radius(i));
    check_domain_scale(s, rmax);
  }
  bed.extent = measure_bed(s, bed.particles);
  return bed;
}

}  // namespace granmix
