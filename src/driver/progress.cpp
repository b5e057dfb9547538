// Progress lines (see progress.hpp).
#include "driver/progress.hpp"

#include <granmix/float_index.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace granmix {

std::string format_duration(double s) {
  char buf[64];
  if (!(s >= 0) || !std::isfinite(s)) return "?";
  if (s >= 3.6e12)
    std::snprintf(buf, sizeof buf, "%.3g h", s / 3600);  // beyond a billion hours: no minutes
  else if (s < 60)
    std::snprintf(buf, sizeof buf, "%.1f s", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%d min %02d s", static_cast<int>(s / 60), static_cast<int>(s) % 60);
  else
    std::snprintf(buf, sizeof buf, "%d h %02d min", static_cast<int>(s / 3600), static_cast<int>(s / 60) % 60);
  return buf;
}

Progress::Progress(std::ostream* out, bool terminal, std::string label, double total_time, std::int64_t total_steps)
    : out_(out),
      terminal_(terminal),
      label_(std::move(label)),
      total_time_(total_time),
      total_steps_(total_steps),
      start_(clock::now()),
      last_print_(start_) {}

double Progress::elapsed() const { return std::chrono::duration<double>(clock::now() - start_).count(); }

std::string Progress::line(double t, std::int64_t steps) const {
  const double wall = elapsed();
  const double rate = wall > 0 ? static_cast<double>(steps) / wall : 0;
  const double fraction = total_time_ > 0 ? std::clamp(t / total_time_, 0.0, 1.0) : 1.0;
  const double eta = rate > 0 ? static_cast<double>(total_steps_ - steps) / rate : -1;
  char buf[256];
  std::string bar;
  if (terminal_) {
    const int width = 24, filled = clamped_count(fraction * width, 0, width);
    bar = "[" + std::string(filled, '#') + std::string(width - filled, '.') + "] ";
  }
  std::snprintf(buf, sizeof buf, "%s%3.0f%%  t = %.4g / %.4g s  %.0f steps/s  ETA %s", bar.c_str(), 100 * fraction, t,
                total_time_, rate, format_duration(eta).c_str());
  return label_ + ": " + buf;
}

void Progress::update(double t, std::int64_t steps) {
  if (!out_ || (total_time_ > 0 && t >= total_time_)) return;  // finish() reports the end
  const auto now = clock::now();
  const double since = std::chrono::duration<double>(now - last_print_).count();
  if (terminal_) {
    if (since < 0.25) return;
    *out_ << "\r" << line(t, steps) << "\x1b[K" << std::flush;  // erase the rest of a longer old line
  } else {
    const bool decile = total_time_ > 0 && t >= next_decile_ * 0.1 * total_time_;
    if (!decile && since < 30) return;
    while (total_time_ > 0 && t >= next_decile_ * 0.1 * total_time_) ++next_decile_;
    *out_ << line(t, steps) << std::endl;
  }
  last_print_ = now;
}

void Progress::finish(double t, std::int64_t steps, const std::string& note) {
  if (!out_) return;
  const double wall = elapsed();
  char buf[256];
  std::snprintf(buf, sizeof buf, "t = %.4g s, %lld steps in %s (%.0f steps/s)", t, static_cast<long long>(steps),
                format_duration(wall).c_str(), wall > 0 ? static_cast<double>(steps) / wall : 0.0);
  *out_ << (terminal_ ? "\r" : "") << label_ << ": " << buf;
  if (!note.empty()) *out_ << ", " << note;
  *out_ << (terminal_ ? "\x1b[K\n" : "\n") << std::flush;
}

}  // namespace granmix
