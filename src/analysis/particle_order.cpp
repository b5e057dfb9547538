// The analysis's particle order (see particle_order.hpp).
#include "analysis/particle_order.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

namespace granmix::analysis {

std::vector<std::size_t> order_by_id(const std::vector<std::int64_t>& id, const char* who) {
  std::vector<std::size_t> order(id.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&id](std::size_t a, std::size_t b) { return id[a] < id[b]; });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (id[order[k]] == id[order[k - 1]])
      throw std::invalid_argument(std::string(who) + ": particle id " + std::to_string(id[order[k]]) +
                                  " appears twice");
  return order;
}

void check_unique_ids(const std::vector<std::int64_t>& id, const char* who) { order_by_id(id, who); }

}  // namespace granmix::analysis
