#pragma once
//! The fixed order in which the mixing indices visit particles, whatever order a state stores
//! them in: increasing particle id. Sums taken in it are bitwise the same for every storage
//! order (a snapshot, the engine's host copy, a shuffled test configuration).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace granmix::analysis {

//! The indices of id in increasing id order. Throws std::invalid_argument, naming who, when an
//! id appears twice (the order would not be defined).
std::vector<std::size_t> order_by_id(const std::vector<std::int64_t>& id, const char* who);

//! Throws as order_by_id when an id appears twice.
void check_unique_ids(const std::vector<std::int64_t>& id, const char* who);

}  // namespace granmix::analysis
