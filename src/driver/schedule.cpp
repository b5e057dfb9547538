// Intervals in whole steps (see schedule.hpp).
#include "driver/schedule.hpp"

#include <granmix/float_index.hpp>
#include <scene/input_error.hpp>

#include <cmath>
#include <cstdio>
#include <string>

namespace granmix {

namespace {

constexpr double kMaxSteps = 9007199254740992.0;  // 2^53

}  // namespace

std::int64_t whole_steps(double interval, double dt, const char* key) {
  const double steps = interval / dt;
  if (!(steps < kMaxSteps))
    throw InputError(key, std::string("scene error: ") + key + " = " + message_number(interval) + " s is " +
                              message_number(steps) + " steps of dt = " + message_number(dt) +
                              " s: must be fewer than 2^53 steps");
  return clamped_round(steps, 1, static_cast<std::int64_t>(kMaxSteps));
}

Schedule make_schedule(const Scene& s, double dt, bool settle, bool settle_only) {
  Schedule k;
  k.dt = dt;
  k.steps_per_row = whole_steps(s.output.timeseries_interval, dt, "output.timeseries_interval");
  const auto rows_of = [&k, dt](double interval, const char* key) {
    const double rows = static_cast<double>(whole_steps(interval, dt, key)) / k.steps_per_row;
    return clamped_round(rows, 1, static_cast<std::int64_t>(kMaxSteps)) * k.steps_per_row;
  };
  k.steps_per_snapshot = rows_of(s.output.snapshot_interval, "output.snapshot_interval");
  k.steps_per_checkpoint = rows_of(s.output.checkpoint_interval, "output.checkpoint_interval");
  k.total_steps = settle_only ? 0 : whole_steps(s.time.duration, dt, "time.duration");
  k.settle_steps = settle && s.time.settle > 0 ? whole_steps(s.time.settle, dt, "time.settle") : 0;
  return k;
}

void note_rounding(std::ostream* log, const char* key, double wanted, std::int64_t steps, double dt) {
  const double got = static_cast<double>(steps) * dt;
  if (log && std::fabs(got - wanted) > 1e-9 * wanted)
    *log << "note: " << key << " = " << wanted << " s is " << steps << " steps of dt = " << dt << " s, i.e. " << got
         << " s\n";
}

}  // namespace granmix
