// Doucet's eigenvalue method (see doucet.hpp).
#include "analysis/doucet.hpp"

#include "analysis/particle_order.hpp"

// Eigen's AVX-512 packets go through GCC 12 intrinsics that start from _mm512_undefined_pd(),
// which GCC's own -Wmaybe-uninitialized reports wherever they are inlined: a false positive
// inside the libraries' headers, silenced for them only (as in include/granmix/simd.hpp).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/Eigenvalues>
#pragma GCC diagnostic pop

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace granmix::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

//! The m x 3 Pearson correlations of m property components (m per particle) with the
//! positions (3 per particle), both in one fixed particle order; a component or a coordinate
//! that does not vary gives 0 entries. `varies[a]` says whether component a varied.
Eigen::MatrixXd correlations(const std::vector<double>& property, int m, const std::vector<double>& pos,
                             std::vector<bool>& varies) {
  const std::size_t n = pos.size() / 3;
  std::vector<double> mean_p(static_cast<std::size_t>(m), 0.0), mean_x(3, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < m; ++a) mean_p[a] += property[i * m + a];
    for (int b = 0; b < 3; ++b) mean_x[b] += pos[3 * i + b];
  }
  for (double& v : mean_p) v /= static_cast<double>(n);
  for (double& v : mean_x) v /= static_cast<double>(n);
  Eigen::MatrixXd cross = Eigen::MatrixXd::Zero(m, 3);
  std::vector<double> spp(static_cast<std::size_t>(m), 0.0), sxx(3, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    double dx[3];
    for (int b = 0; b < 3; ++b) {
      dx[b] = pos[3 * i + b] - mean_x[b];
      sxx[b] += dx[b] * dx[b];
    }
    for (int a = 0; a < m; ++a) {
      const double dp = property[i * m + a] - mean_p[a];
      spp[a] += dp * dp;
      for (int b = 0; b < 3; ++b) cross(a, b) += dp * dx[b];
    }
  }
  // Whether a value varies is decided on the values themselves: equal values can leave a
  // rounding residue in their centred sum of squares.
  const auto spread = [n](const std::vector<double>& v, int stride, int a) {
    double lo = v[static_cast<std::size_t>(a)], hi = lo;
    for (std::size_t i = 1; i < n; ++i) {
      lo = std::min(lo, v[i * stride + a]);
      hi = std::max(hi, v[i * stride + a]);
    }
    return hi > lo;
  };
  std::array<bool, 3> moves{};
  for (int b = 0; b < 3; ++b) moves[b] = spread(pos, 3, b);
  varies.assign(static_cast<std::size_t>(m), false);
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(m, 3);
  for (int a = 0; a < m; ++a) {
    varies[a] = spread(property, m, a);
    for (int b = 0; b < 3; ++b)
      if (varies[a] && moves[b]) c(a, b) = cross(a, b) / std::sqrt(spp[a] * sxx[b]);
  }
  return c;
}

}  // namespace

DoucetIndex doucet_radius(const std::vector<double>& x, const std::vector<double>& r,
                          const std::vector<std::int64_t>& id) {
  if (x.size() != 3 * r.size() || id.size() != r.size())
    throw std::invalid_argument("doucet_radius: x (3 per particle), r and id must describe the same particles");
  const std::vector<std::size_t> order = order_by_id(id, "doucet_radius");
  DoucetIndex out{kNaN, {kNaN, kNaN, kNaN}};
  if (order.size() < 2) return out;
  std::vector<double> radius, pos;
  for (const std::size_t i : order) {
    radius.push_back(r[i]);
    pos.insert(pos.end(), {x[3 * i], x[3 * i + 1], x[3 * i + 2]});
  }
  std::vector<bool> varies;
  const Eigen::MatrixXd c = correlations(radius, 1, pos, varies);
  if (!varies[0]) return out;
  out.lambda = c.row(0).squaredNorm();
  if (out.lambda > 0) {
    const double norm = std::sqrt(out.lambda);
    for (int b = 0; b < 3; ++b) out.direction[b] = c(0, b) / norm;
  }
  return out;
}

PositionReference make_position_reference(const std::vector<double>& x, const std::vector<std::int64_t>& id) {
  if (x.size() != 3 * id.size()) throw std::invalid_argument("make_position_reference: x must hold 3 values per id");
  PositionReference ref;
  for (const std::size_t i : order_by_id(id, "make_position_reference")) {
    ref.id.push_back(id[i]);
    ref.x.insert(ref.x.end(), {x[3 * i], x[3 * i + 1], x[3 * i + 2]});
  }
  return ref;
}

DoucetIndex doucet_position(const std::vector<double>& x, const std::vector<std::int64_t>& id,
                            const PositionReference& reference) {
  if (x.size() != 3 * id.size()) throw std::invalid_argument("doucet_position: x must hold 3 values per id");
  const std::vector<std::size_t> order = order_by_id(id, "doucet_position");
  DoucetIndex out{kNaN, {kNaN, kNaN, kNaN}};
  if (order.size() < 2 || order.size() != reference.size()) return out;
  std::vector<double> pos;
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (id[order[k]] != reference.id[k]) return out;
    pos.insert(pos.end(), {x[3 * order[k]], x[3 * order[k] + 1], x[3 * order[k] + 2]});
  }
  std::vector<bool> varies;
  const Eigen::MatrixXd c = correlations(reference.x, 3, pos, varies);
  const Eigen::Matrix3d m = c * c.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(m);
  out.lambda = eigen.eigenvalues()(2);
  if (out.lambda > 0) {
    Eigen::Vector3d v = eigen.eigenvectors().col(2);
    int largest = 0;
    for (int b = 1; b < 3; ++b)
      if (std::abs(v(b)) > std::abs(v(largest))) largest = b;
    if (v(largest) < 0) v = -v;
    for (int b = 0; b < 3; ++b) out.direction[b] = v(b);
  }
  return out;
}

}  // namespace granmix::analysis
