// Local mean velocity, mixing parameters and their time average (see mixing.hpp).
#include "analysis/mixing.hpp"

#include <granmix/float_index.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace granmix::analysis {

namespace {

using Rows = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>;

void check_state(const std::vector<double>& x, const std::vector<double>& v, double rv, const char* who) {
  if (x.size() % 3 != 0 || v.size() != x.size()) {
    throw std::invalid_argument(std::string(who) + ": x and v must both hold 3 values per particle");
  }
  if (!(rv > 0) || !std::isfinite(rv)) throw std::invalid_argument(std::string(who) + ": rv must be finite and > 0");
  for (double u : x) {
    if (!std::isfinite(u)) throw std::invalid_argument(std::string(who) + ": non-finite particle position");
  }
}

//! The analysis's search within rv, on the host: particles binned into a regular grid over
//! their bounding box, cells of edge >= rv per axis, so every j within rv of i lies in the
//! 3 x 3 x 3 block of cells around i's cell.
class RadiusSearchGrid {
 public:
  RadiusSearchGrid(const Rows& x, double rv) {
    const std::size_t n = static_cast<std::size_t>(x.rows());
    std::array<double, 3> extent{};
    for (int k = 0; k < 3; ++k) {
      lo_[k] = n > 0 ? x.col(k).minCoeff() : 0.0;
      extent[k] = n > 0 ? x.col(k).maxCoeff() - lo_[k] : 0.0;
    }
    // The margin keeps the edge strictly above rv, so rounding in the cell index of a pair at
    // distance exactly rv cannot put them two cells apart.
    double edge = rv * (1 + 1e-9);
    // A stray far-away particle would make the grid huge: coarsen (still correct, slower)
    // until there are at most a few cells per particle.
    const double max_cells = 4.0 * static_cast<double>(n) + 64.0;
    for (;;) {
      double cells = 1;
      for (int k = 0; k < 3; ++k) cells *= std::max(1.0, std::floor(extent[k] / edge));
      if (cells <= max_cells) break;
      edge *= 2;
    }
    for (int k = 0; k < 3; ++k) {
      n_[k] = clamped_count(extent[k] / edge, 1, std::numeric_limits<int>::max());
      edge_[k] = extent[k] > 0 ? extent[k] / n_[k] : 1.0;
    }
    // Counting sort by cell: within a cell the particles keep increasing index order.
    cell_of_.resize(n);
    start_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2] + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      std::array<int, 3> c = coords(x.row(static_cast<Eigen::Index>(i)));
      cell_of_[i] = linear(c);
      ++start_[cell_of_[i] + 1];
    }
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    order_.resize(n);
    std::vector<std::size_t> next(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order_[next[cell_of_[i]]++] = i;
  }

  std::array<int, 3> coords(const Eigen::Ref<const Eigen::RowVector3d>& p) const {
    std::array<int, 3> c{};
    for (int k = 0; k < 3; ++k) {
      c[k] = clamped_cell((p[k] - lo_[k]) / edge_[k], n_[k]);
    }
    return c;
  }

  //! Calls f(j) for every particle j in the cells next to (and including) cell c.
  template <class F>
  void for_each_near(const std::array<int, 3>& c, F&& f) const {
    for (int cz = std::max(0, c[2] - 1); cz <= std::min(n_[2] - 1, c[2] + 1); ++cz) {
      for (int cy = std::max(0, c[1] - 1); cy <= std::min(n_[1] - 1, c[1] + 1); ++cy) {
        for (int cx = std::max(0, c[0] - 1); cx <= std::min(n_[0] - 1, c[0] + 1); ++cx) {
          const std::size_t cell = linear({cx, cy, cz});
          for (std::size_t s = start_[cell]; s < start_[cell + 1]; ++s) f(order_[s]);
        }
      }
    }
  }

 private:
  std::size_t linear(const std::array<int, 3>& c) const {
    return (static_cast<std::size_t>(c[2]) * n_[1] + c[1]) * n_[0] + c[0];
  }

  std::array<double, 3> lo_{}, edge_{};
  std::array<int, 3> n_{};
  std::vector<std::size_t> cell_of_, start_, order_;
};

}  // namespace

std::vector<double> local_mean_velocity(const std::vector<double>& x, const std::vector<double>& v, double rv) {
  check_state(x, v, rv, "local_mean_velocity");
  const Eigen::Index n = static_cast<Eigen::Index>(x.size() / 3);
  const Rows pos(x.data(), n, 3), vel(v.data(), n, 3);
  const RadiusSearchGrid grid(pos, rv);
  const double rv2 = rv * rv;
  std::vector<double> mean(x.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::RowVector3d xi = pos.row(i);
    Eigen::RowVector3d sum = Eigen::RowVector3d::Zero();
    std::size_t count = 0;
    grid.for_each_near(grid.coords(xi), [&](std::size_t j) {
      const double dx = x[3 * j] - xi[0], dy = x[3 * j + 1] - xi[1], dz = x[3 * j + 2] - xi[2];
      if (dx * dx + dy * dy + dz * dz <= rv2) {
        sum += vel.row(static_cast<Eigen::Index>(j));
        ++count;
      }
    });
    // count >= 1: i is its own neighbour.
    Eigen::Map<Eigen::RowVector3d>(mean.data() + 3 * i) = sum / static_cast<double>(count);
  }
  return mean;
}

MixingParameters mixing_parameters(const std::vector<double>& x, const std::vector<double>& v, double rv) {
  check_state(x, v, rv, "mixing_parameters");
  if (x.empty()) throw std::invalid_argument("mixing_parameters: no particles");
  const std::vector<double> mean = local_mean_velocity(x, v, rv);
  const Eigen::Index n = static_cast<Eigen::Index>(x.size() / 3);
  const Rows vel(v.data(), n, 3), vbar(mean.data(), n, 3);
  const Eigen::RowVector3d ms = (vel - vbar).array().square().colwise().sum() / static_cast<double>(n);
  MixingParameters p;
  p.Pi_x = std::sqrt(ms[0]);
  p.Pi_y = std::sqrt(ms[1]);
  p.Pi_z = std::sqrt(ms[2]);
  p.Pi = std::sqrt(ms.sum());
  return p;
}

double integrated(const std::vector<double>& t, const std::vector<double>& f, double a, double b) {
  // f on the segment [t[k], t[k+1]] at time s, linear in s.
  auto value_at = [&](std::size_t k, double s) {
    const double lo = f[k], hi = f[k + 1];
    if (s == t[k + 1]) return hi;  // exact at the samples: the plain trapezoidal rule
    return lo + (hi - lo) * (s - t[k]) / (t[k + 1] - t[k]);
  };
  double integral = 0;
  for (std::size_t k = 0; k + 1 < t.size() && k + 1 < f.size(); ++k) {
    const double lo = std::max(t[k], a), hi = std::min(t[k + 1], b);
    if (hi <= lo) continue;
    integral += 0.5 * (hi - lo) * (value_at(k, lo) + value_at(k, hi));
  }
  return integral;
}

double integrated_square(const std::vector<double>& t, const std::vector<double>& p, double a, double b) {
  std::vector<double> squares(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) squares[k] = p[k] * p[k];
  return integrated(t, squares, a, b);
}

double time_mean(const std::vector<double>& t, const std::vector<double>& f, double a, double b) {
  if (t.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double lo = std::max(a, t.front()), hi = std::min(b, t.back());
  if (!(hi > lo)) return std::numeric_limits<double>::quiet_NaN();
  return integrated(t, f, lo, hi) / (hi - lo);
}

TimeAverage time_averaged(const std::vector<double>& t, const std::vector<double>& Pi_x,
                          const std::vector<double>& Pi_y, const std::vector<double>& Pi_z, double t1, double t2) {
  const std::size_t n = t.size();
  if (Pi_x.size() != n || Pi_y.size() != n || Pi_z.size() != n) {
    throw std::invalid_argument("time_averaged: t, Pi_x, Pi_y and Pi_z must have equal length");
  }
  if (!(t1 < t2)) throw std::invalid_argument("time_averaged: the window must satisfy t1 < t2");
  for (std::size_t k = 1; k < n; ++k) {
    if (!(t[k] > t[k - 1])) {
      throw std::invalid_argument("time_averaged: times must increase strictly (t[" + std::to_string(k) +
                                  "] = " + std::to_string(t[k]) + " after " + std::to_string(t[k - 1]) + ")");
    }
  }
  TimeAverage out;
  out.samples =
      static_cast<std::size_t>(std::count_if(t.begin(), t.end(), [&](double s) { return s >= t1 && s <= t2; }));
  if (out.samples < 2) {
    throw std::invalid_argument("time_averaged: the window [" + std::to_string(t1) + ", " + std::to_string(t2) +
                                "] s holds " + std::to_string(out.samples) + " sample(s), at least 2 are needed");
  }
  out.t1 = std::max(t1, t.front());
  out.t2 = std::min(t2, t.back());

  const std::vector<double>* pi[3] = {&Pi_x, &Pi_y, &Pi_z};
  double mean_square[3];
  for (int axis = 0; axis < 3; ++axis)
    mean_square[axis] = integrated_square(t, *pi[axis], out.t1, out.t2) / (out.t2 - out.t1);
  out.P_B_x = std::sqrt(mean_square[0]);
  out.P_B_y = std::sqrt(mean_square[1]);
  out.P_B_z = std::sqrt(mean_square[2]);
  out.P_B = std::sqrt(mean_square[0] + mean_square[1] + mean_square[2]);
  return out;
}

}  // namespace granmix::analysis
