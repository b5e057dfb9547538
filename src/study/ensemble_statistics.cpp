// Statistics of a setting's members (see ensemble_statistics.hpp).
#include "study/ensemble_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace granmix::study {

MemberStatistics member_statistics(const std::vector<double>& values) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  MemberStatistics s{0, nan, nan, nan, nan};
  double sum = 0;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    ++s.count;
    sum += v;
    s.min = s.count == 1 ? v : std::min(s.min, v);
    s.max = s.count == 1 ? v : std::max(s.max, v);
  }
  if (s.count == 0) return s;
  s.mean = sum / static_cast<double>(s.count);
  if (s.count < 2) return s;
  double squares = 0;
  for (double v : values)
    if (std::isfinite(v)) squares += (v - s.mean) * (v - s.mean);
  s.sem = std::sqrt(squares / static_cast<double>(s.count - 1) / static_cast<double>(s.count));
  return s;
}

std::vector<bool> jammed_members(const std::vector<double>& p_b) {
  std::vector<double> finite;
  for (double v : p_b)
    if (std::isfinite(v)) finite.push_back(v);
  std::vector<bool> jammed(p_b.size(), false);
  if (finite.empty()) return jammed;
  std::sort(finite.begin(), finite.end());
  const std::size_t n = finite.size();
  const double median = n % 2 ? finite[n / 2] : 0.5 * (finite[n / 2 - 1] + finite[n / 2]);
  for (std::size_t i = 0; i < p_b.size(); ++i) jammed[i] = std::isfinite(p_b[i]) && p_b[i] < 0.5 * median;
  return jammed;
}

}  // namespace granmix::study
