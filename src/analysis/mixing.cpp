// Local mean velocity, mixing parameters and their time average (see mixing.hpp).
#include "analysis/mixing.hpp"

#include "analysis/radius_search_grid.hpp"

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

}  // namespace

std::vector<double> local_mean_velocity(const std::vector<double>& x, const std::vector<double>& v, double rv) {
  check_state(x, v, rv, "local_mean_velocity");
  const Eigen::Index n = static_cast<Eigen::Index>(x.size() / 3);
  const Rows pos(x.data(), n, 3), vel(v.data(), n, 3);
  const RadiusSearchGrid grid(x, rv);
  const double rv2 = rv * rv;
  std::vector<double> mean(x.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::RowVector3d xi = pos.row(i);
    Eigen::RowVector3d sum = Eigen::RowVector3d::Zero();
    std::size_t count = 0;
    grid.for_each_near(grid.coords(&x[3 * static_cast<std::size_t>(i)]), [&](std::size_t j) {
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
