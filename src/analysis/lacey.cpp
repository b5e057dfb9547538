// Lacey's mixing index (see lacey.hpp).
#include "analysis/lacey.hpp"

#include "analysis/particle_order.hpp"

#include <granmix/float_index.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>

namespace granmix::analysis {

namespace {

//! One particle of the two classes in its cell.
struct Member {
  std::array<int, 3> cell;
  std::int64_t id;
  std::size_t index;
};

bool before(const Member& a, const Member& b) {
  return std::tie(a.cell[2], a.cell[1], a.cell[0], a.id) < std::tie(b.cell[2], b.cell[1], b.cell[0], b.id);
}

}  // namespace

LaceyIndex lacey_index(const std::vector<double>& x, const std::vector<double>& r, const std::vector<std::int64_t>& id,
                       const std::vector<SizeClass>& classes, const LaceyParams& params) {
  if (x.size() != 3 * r.size() || id.size() != r.size() || classes.size() != r.size())
    throw std::invalid_argument("lacey_index: x (3 per particle), r, id and classes must describe the same particles");
  check_unique_ids(id, "lacey_index");
  if (!(params.cell > 0) || !std::isfinite(params.cell)) throw std::invalid_argument("lacey_index: cell must be > 0");
  if (params.min_count < 1) throw std::invalid_argument("lacey_index: min_count must be >= 1");
  std::array<int, 3> cells{};
  std::array<double, 3> edge{};
  for (int k = 0; k < 3; ++k) {
    const double extent = params.hi[k] - params.lo[k];
    if (!(extent > 0) || !std::isfinite(extent)) throw std::invalid_argument("lacey_index: the box is empty");
    cells[k] = clamped_count(extent / params.cell, 1, std::numeric_limits<int>::max());
    edge[k] = extent / cells[k];
  }

  std::vector<Member> members;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (classes[i] == SizeClass::neither) continue;
    Member m{{}, id[i], i};
    for (int k = 0; k < 3; ++k) m.cell[k] = clamped_cell((x[3 * i + k] - params.lo[k]) / edge[k], cells[k]);
    members.push_back(m);
  }
  std::sort(members.begin(), members.end(), before);

  // Per counted cell: its content w and its small particles' part of it, in cell order.
  const bool by_volume = params.fraction == LaceyFraction::volume;
  std::vector<double> content, small_content;
  std::size_t counted = 0;
  for (std::size_t a = 0; a < members.size();) {
    std::size_t b = a;
    double w = 0, ws = 0;
    for (; b < members.size() && members[b].cell == members[a].cell; ++b) {
      const std::size_t i = members[b].index;
      const double part = by_volume ? r[i] * r[i] * r[i] : 1.0;
      w += part;
      if (classes[i] == SizeClass::small) ws += part;
    }
    if (static_cast<std::int64_t>(b - a) >= params.min_count) {
      content.push_back(w);
      small_content.push_back(ws);
      counted += b - a;
    }
    a = b;
  }

  const double nan = std::numeric_limits<double>::quiet_NaN();
  LaceyIndex out{nan, nan, nan, nan, content.size(), counted};
  if (content.empty()) return out;
  double total = 0, total_small = 0;
  for (std::size_t c = 0; c < content.size(); ++c) {
    total += content[c];
    total_small += small_content[c];
  }
  out.p = total_small / total;
  double spread = 0;
  for (std::size_t c = 0; c < content.size(); ++c) {
    const double d = small_content[c] / content[c] - out.p;
    spread += content[c] * d * d;
  }
  out.sigma2 = spread / total;
  out.n = static_cast<double>(counted) / static_cast<double>(content.size());
  const double sigma0 = out.p * (1 - out.p), sigma_random = sigma0 / out.n;
  if (sigma0 > 0 && sigma0 - sigma_random > 0) out.M = (sigma0 - out.sigma2) / (sigma0 - sigma_random);
  return out;
}

}  // namespace granmix::analysis
