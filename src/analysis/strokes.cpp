// A run stroke by stroke (see strokes.hpp).
#include "analysis/strokes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace granmix::analysis {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

//! The index of the sample nearest to s (t non-empty, increasing).
std::size_t nearest_sample(const std::vector<double>& t, double s) {
  const auto it = std::lower_bound(t.begin(), t.end(), s);
  if (it == t.begin()) return 0;
  if (it == t.end()) return t.size() - 1;
  const std::size_t k = static_cast<std::size_t>(it - t.begin());
  return (t[k] - s) < (s - t[k - 1]) ? k : k - 1;
}
}  // namespace

double block_standard_error(const std::vector<double>& blocks) {
  const std::size_t n = blocks.size();
  if (n < 2) return kNaN;
  double mean_square = 0;
  for (double b : blocks) mean_square += b * b;
  mean_square /= static_cast<double>(n);
  double variance = 0;  // of b_k^2, unbiased
  for (double b : blocks) variance += (b * b - mean_square) * (b * b - mean_square);
  variance /= static_cast<double>(n - 1);
  const double p_b = std::sqrt(mean_square);
  if (!(p_b > 0)) return 0;
  return std::sqrt(variance / static_cast<double>(n)) / (2 * p_b);
}

StrokeBlocks stroke_blocks(const StrokeSeries& s, double t1, double t2, const BarMotion& bar, double dt) {
  const std::size_t n = s.t.size();
  if (s.Pi_x.size() != n || s.Pi_y.size() != n || s.Pi_z.size() != n)
    throw std::invalid_argument("stroke_blocks: t and the Pi columns must have equal length");
  const bool with_pi = s.Pi.size() == n;
  const bool with_bar = s.bar_position.size() == n && s.bar_stalled_steps.size() == n && n > 0;
  if (!(t1 < t2)) throw std::invalid_argument("stroke_blocks: the window must satisfy t1 < t2");
  if (!(bar.period > 0)) throw std::invalid_argument("stroke_blocks: the bar's period must be > 0");
  if (!(dt > 0)) throw std::invalid_argument("stroke_blocks: dt must be > 0");
  StrokeBlocks out;
  out.p_b = out.p_b_sem = kNaN;
  if (n < 2) return out;
  const double lo = std::max(t1, s.t.front()), hi = std::min(t2, s.t.back());
  const double half = 0.5 * bar.period;
  std::vector<double> blocks;
  for (double k = std::max(0.0, std::ceil(lo / half - 1e-9)); (k + 1) * half <= hi * (1 + 1e-12); k += 1) {
    Stroke st;
    st.index = static_cast<std::size_t>(k);
    st.t1 = k * half;
    st.t2 = (k + 1) * half;
    const auto inside = std::count_if(s.t.begin(), s.t.end(), [&](double x) { return x >= st.t1 && x <= st.t2; });
    if (inside < 2) continue;
    st.p_b = time_averaged(s.t, s.Pi_x, s.Pi_y, s.Pi_z, st.t1, st.t2);
    st.pi_mean = with_pi ? time_mean(s.t, s.Pi, st.t1, st.t2) : kNaN;
    st.stalled = st.travel = kNaN;
    if (with_bar) {
      double stalled_steps = 0, far = 0;
      const std::size_t first = nearest_sample(s.t, st.t1);
      const double start = s.bar_position[first];
      const bool forward = st.index % 2 == 0;
      for (std::size_t i = first + 1; i < n && s.t[i] <= st.t2 + 0.5 * dt; ++i) {
        stalled_steps += s.bar_stalled_steps[i];  // the steps since the previous row
        far = std::max(far, forward ? s.bar_position[i] - start : start - s.bar_position[i]);
      }
      st.stalled = stalled_steps / std::round((st.t2 - st.t1) / dt);
      st.travel = far;
    }
    blocks.push_back(st.p_b.P_B);
    out.strokes.push_back(st);
  }
  if (!blocks.empty()) {
    double mean_square = 0;
    for (double b : blocks) mean_square += b * b;
    out.p_b = std::sqrt(mean_square / static_cast<double>(blocks.size()));
  }
  out.p_b_sem = block_standard_error(blocks);
  return out;
}

}  // namespace granmix::analysis
