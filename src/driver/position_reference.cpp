// The t = 0 positions of Doucet_position (see position_reference.hpp).
#include "driver/position_reference.hpp"

#include <io/io_error.hpp>
#include <io/reader.hpp>

#include <algorithm>

namespace granmix {

analysis::PositionReference position_reference(const Snapshot& t0) {
  return analysis::make_position_reference(t0.x, t0.id);
}

std::optional<analysis::PositionReference> restart_position_reference(const Checkpoint& c, const std::string& output,
                                                                      std::string* why) {
  if (!c.t0_id.empty()) return analysis::PositionReference{c.t0_id, c.t0_x};
  auto none = [why](const std::string& reason) {
    if (why) *why = reason;
    return std::nullopt;
  };
  Snapshot first;
  try {
    const std::vector<std::size_t> indices = snapshot_indices(output);
    if (indices.empty() || indices.front() != 0) return none(output + " has no snapshot 000000");
    first = read_snapshot(output, 0);
  } catch (const IoError& e) {
    return none(e.what());
  }
  if (first.t != 0) return none("snapshot 000000 of " + output + " is at t = " + std::to_string(first.t) + " s, not 0");
  std::vector<std::int64_t> ids(static_cast<std::size_t>(c.particles.size()));
  for (int i = 0; i < c.particles.size(); ++i) ids[static_cast<std::size_t>(i)] = c.particles.gid(i);
  std::sort(ids.begin(), ids.end());
  analysis::PositionReference reference = position_reference(first);
  if (reference.id != ids) return none("snapshot 000000 of " + output + " holds other particles than the checkpoint");
  return reference;
}

void store_position_reference(const analysis::PositionReference& reference, Checkpoint& c) {
  c.t0_id = reference.id;
  c.t0_x = reference.x;
}

}  // namespace granmix
