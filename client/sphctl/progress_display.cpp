#include "progress_display.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace sph::cli {

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "--";
  char b[32];
  const long t = long(s + 0.5);
  if (t >= 3600) std::snprintf(b, sizeof b, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else if (t >= 60) std::snprintf(b, sizeof b, "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(b, sizeof b, "%.1fs", s);
  return b;
}

ProgressDisplay::ProgressDisplay(std::FILE* out, bool force_plain)
    : out_(out), tty_(!force_plain && isatty(fileno(out))) {}

void ProgressDisplay::on_progress(const Progress& p) {
  const double frac = p.end_time > 0 ? std::clamp(p.time / p.end_time, 0.0, 1.0) : 0;
  if (tty_) {
    const int width = 30;
    const int fill = int(frac * width);
    std::string bar(std::size_t(fill), '#');
    bar.resize(width, '.');
    std::fprintf(out_, "\r[%s] %5.1f%% t=%.4gs step %ld dt=%.2es (%s) %.3g p-steps/s ETA %s   ", bar.c_str(),
                 100 * frac, p.time, p.step, p.dt, p.dt_limit.c_str(), p.particle_steps_per_s,
                 format_duration(p.eta_s).c_str());
    bar_drawn_ = true;
  } else {
    std::fprintf(out_,
                 "progress %5.1f%% t=%.6g s step=%ld dt=%.3e s limit=%s wall=%.1f s eta=%s "
                 "particle_steps_per_s=%.4g max_density_error=%.3e kinetic_energy=%.4g\n",
                 100 * frac, p.time, p.step, p.dt, p.dt_limit.c_str(), p.wall_s, format_duration(p.eta_s).c_str(),
                 p.particle_steps_per_s, p.max_density_error, p.kinetic_energy);
  }
  std::fflush(out_);
}

void ProgressDisplay::on_log(const std::string& line) {
  if (bar_drawn_) std::fputc('\n', out_);
  bar_drawn_ = false;
  std::fprintf(out_, "%s\n", line.c_str());
  std::fflush(out_);
}

void ProgressDisplay::finish() {
  if (bar_drawn_) std::fputc('\n', out_);
  bar_drawn_ = false;
  std::fflush(out_);
}

}  // namespace sph::cli
