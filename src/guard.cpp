// The stability guard's limits from the engine configuration and its error (see guard.hpp).
#include <granmix/engine_config.hpp>
#include <granmix/guard.hpp>

#include <sstream>

namespace granmix {

GuardLimits guard_limits(const EngineConfig& c) {
  GuardLimits g;
  if (guard_limit_on(c.guard_overlap)) g.pair_overlap = c.guard_overlap;
  g.body_overlap = body_overlap_limit(c.guard_overlap);
  if (guard_limit_on(c.guard_speed)) g.speed_sq = c.guard_speed * c.guard_speed;
  const Vec3 margin{c.guard_margin, c.guard_margin, c.guard_margin};
  g.lo = c.grid_lo - margin;
  g.hi = c.grid_hi + margin;
  return g;
}

EngineError guard_error(const GuardRecord& r, const EngineConfig& config, std::int64_t steps, std::int64_t step, real t,
                        real speed) {
  std::ostringstream msg;
  msg << "stability guard tripped within the " << steps << " steps before step " << step << " (t = " << t
      << " s, dt = " << config.dt << " s):";
  if (r.flags & kErrorNonFinite)
    msg << " non-finite position or velocity (NaN/Inf) of particle id " << r.nonfinite_id << ";";
  if (r.flags & kErrorOutside)
    msg << " particle id " << r.outside_id << " left the domain (beyond " << config.guard_margin << " m);";
  if (r.flags & kErrorOverlap)
    msg << " overlap of " << r.worst_overlap << " x the reduced radius (limit " << config.guard_overlap
        << ") at particle id " << r.overlap_id << " (walls and bar: x the radius, limit "
        << body_overlap_limit(config.guard_overlap) << ");";
  if (r.flags & kErrorSpeed)
    msg << " particle id " << r.speed_id << " moves at " << speed << " m/s (limit " << config.guard_speed << " m/s);";
  // Overlap grows with the impact speed, not with dt, once dt resolves the contact; halving dt
  // is the first remedy when the contact is under-resolved (the time-step check before a run,
  // check_time_step in src/scene/engine_config.hpp, tells how far dt is from resolving it).
  const real suggested = 0.5 * config.dt;
  msg << " suggested dt <= " << suggested << " s";
  EngineError e(msg.str(), r.flags);
  e.nonfinite_id = r.nonfinite_id;
  e.outside_id = r.outside_id;
  e.overlap_id = r.overlap_id;
  e.speed_id = r.speed_id;
  e.worst_overlap = r.worst_overlap;
  e.speed = speed;
  e.suggested_dt = suggested;
  e.step = step;
  e.time = t;
  e.dt = config.dt;
  return e;
}

}  // namespace granmix
