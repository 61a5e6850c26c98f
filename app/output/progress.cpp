#include "app/output/progress.hpp"

#include "model/core/number_text.hpp"

#include <cmath>
#include <cstdio>

namespace blunt {
namespace {

std::string readable_rate(double per_second) {
  if (per_second >= 1e6) return number_text("%.1fM", per_second / 1e6);
  if (per_second >= 1e4) return number_text("%.0fk", per_second / 1e3);
  if (per_second >= 1e3) return number_text("%.1fk", per_second / 1e3);
  return number_text("%.0f", per_second);
}

std::string readable_wall(double seconds) {
  if (seconds < 60) return number_text("%.0f s", seconds);
  if (seconds < 3600) return number_text("%.0f min", seconds / 60);
  return number_text("%.1f h", seconds / 3600);
}

} // namespace

std::string readable_time(double seconds) {
  const double a = std::abs(seconds);
  if (a == 0) return "0 s";
  if (a < 1e-3) return number_text("%.4g us", seconds * 1e6);
  if (a < 1) return number_text("%.4g ms", seconds * 1e3);
  return number_text("%.4g s", seconds);
}

std::string progress_text(const Progress& p) {
  std::string s = "t = " + readable_time(p.time) + " / " + readable_time(p.end_time);
  if (p.end_time > 0) s += number_text(" (%.0f%%)", 100 * p.time / p.end_time);
  s += "  " + std::to_string(p.steps) + " steps";
  if (p.wall_seconds > 0) {
    s += "  " + readable_rate(p.steps / p.wall_seconds) + " steps/s";
    // Simulated time per wall second has been steady in explicit runs (dt changes slowly), so
    // a linear extrapolation is an honest ETA.
    if (p.time > 0 && p.end_time > p.time)
      s += "  ETA " + readable_wall((p.end_time - p.time) * p.wall_seconds / p.time);
  }
  return s;
}

namespace {
constexpr double kLogPercentStep = 5;   // % of the simulated time between two log lines
constexpr double kLogQuietSeconds = 60; // wall time after which a log line is written anyway

long percent_step(const Progress& p) {
  return p.end_time > 0 ? long(std::floor(100 * p.time / p.end_time / kLogPercentStep)) : 0;
}
} // namespace

bool ProgressLine::due_in_log(const Progress& p) const {
  return percent_step(p) > logged_step_ || p.wall_seconds - logged_wall_ >= kLogQuietSeconds;
}

void ProgressLine::on_progress(const Progress& p) {
  if (style_ == ProgressStyle::log) {
    if (!due_in_log(p)) return;
    logged_step_ = percent_step(p);
    logged_wall_ = p.wall_seconds;
    out_ << "progress: " << progress_text(p) << '\n' << std::flush;
    return;
  }
  out_ << '\r' << progress_text(p) << "\033[K" << std::flush; // erase the rest of the old line
  shown_ = true;
}

void ProgressLine::finish() {
  if (shown_) out_ << '\n' << std::flush;
  shown_ = false;
}

} // namespace blunt
