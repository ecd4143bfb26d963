#include "progress_display.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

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

namespace {

int terminal_columns(std::FILE* out) {
  winsize w{};
  if (ioctl(fileno(out), TIOCGWINSZ, &w) == 0 && w.ws_col > 0) return w.ws_col;
  if (const char* c = std::getenv("COLUMNS")) {
    const int n = std::atoi(c);
    if (n > 0) return n;
  }
  return 80;
}

std::string printed(const char* fmt, auto... args) {
  char b[160];
  std::snprintf(b, sizeof b, fmt, args...);
  return b;
}

}  // namespace

std::string fit_progress_line(const Progress& p, int columns) {
  const double frac = p.end_time > 0 ? std::clamp(p.time / p.end_time, 0.0, 1.0) : 0;
  // What always shows, and what goes first when the terminal is narrow (last in this list first).
  const std::string head = printed("%5.1f%% t=%.4gs", 100 * frac, p.time);
  const std::string eta = "ETA " + format_duration(p.eta_s);
  std::vector<std::string> optional = {printed("step %ld", p.step),
                                       printed("dt=%.2es (%s)", p.dt, p.dt_limit.c_str()),
                                       printed("%.3g p-steps/s", p.particle_steps_per_s)};
  const int room = std::max(20, columns - 1);  // the last column would wrap on some terminals
  auto text = [&] {
    std::string t = head;
    for (const auto& o : optional) t += " " + o;
    return t + " " + eta;
  };
  while (!optional.empty() && int(text().size()) + 2 + 10 > room) optional.pop_back();
  const std::string t = text();
  const int bar_width = std::clamp(room - int(t.size()) - 3, 0, 30);
  std::string line;
  if (bar_width >= 5) {
    std::string bar(std::size_t(frac * bar_width), '#');
    bar.resize(std::size_t(bar_width), '.');
    line = "[" + bar + "] ";
  }
  line += t;
  if (int(line.size()) > room) line.resize(std::size_t(room));
  return line;
}

ProgressDisplay::ProgressDisplay(std::FILE* out, bool force_plain)
    : out_(out), tty_(!force_plain && isatty(fileno(out))) {}

void ProgressDisplay::on_progress(const Progress& p) {
  const double frac = p.end_time > 0 ? std::clamp(p.time / p.end_time, 0.0, 1.0) : 0;
  if (tty_) {
    // Fitted to the terminal's width now (it may have been resized), and the rest of the old line
    // cleared (ESC [K), so nothing of a longer earlier line is left behind.
    std::fprintf(out_, "\r%s\033[K", fit_progress_line(p, terminal_columns(out_)).c_str());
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
  if (bar_drawn_) std::fputs("\r\033[K", out_);  // the log line takes the bar's place; the next progress redraws it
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
