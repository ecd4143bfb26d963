#include "sph/caselib/study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sph/caselib/case_file.hpp"

namespace sph::caselib {

double fit_slope(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = std::min(x.size(), y.size());
  if (n < 2) return 0;
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= double(n);
  my /= double(n);
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return sxx > 0 ? sxy / sxx : 0;
}

StudyResult run_study(const v1::CaseSpec& base, const StudyOptions& opt, RunObserver* obs) {
  if (opt.values.size() < 2) throw CaseError({{"--vary", "", "a study needs at least two values"}});
  if (opt.error.empty()) throw CaseError({{"--error", "", "name the summary error to compare, e.g. velocity_rel_l2"}});
  // Every point is validated before the first one runs: a bad value is refused up front.
  std::vector<SimulationConfig> cfgs;
  std::vector<std::string> texts;  // each point's case, for its frames.h5
  StudyResult r;
  for (const auto& v : opt.values) {
    v1::CaseSpec c = base;
    set_field(c, opt.parameter, v);
    cfgs.push_back(to_config(c));
    texts.push_back(to_json(c));
    StudyPoint p;
    p.value = v;
    try {
      p.parameter = std::stod(v);
    } catch (const std::exception&) {
      throw CaseError({{opt.parameter, v, "a study varies a number"}});
    }
    if (!(p.parameter > 0)) throw CaseError({{opt.parameter, v, "a study's values must be > 0 (they are logged)"}});
    r.points.push_back(p);
  }
  if (cfgs[0].reference.kind == ReferenceKind::kNone)
    throw CaseError({{"reference", "", "a study compares errors: the case needs a reference"}});
  std::filesystem::create_directories(opt.out_dir);
  std::vector<double> lp, le, lw;
  for (std::size_t k = 0; k < cfgs.size(); ++k) {
    RunOptions ro = opt.run;
    ro.out_dir = opt.out_dir + "/point_" + std::to_string(k);
    ro.case_json = texts[k];
    if (obs) obs->on_log(opt.parameter + " = " + opt.values[k] + " (" + std::to_string(k + 1) + " of " +
                         std::to_string(cfgs.size()) + ")");
    r.points[k].summary = run_case(cfgs[k], ro, obs);
    const auto& e = r.points[k].summary.errors;
    const auto it = e.find(opt.error);
    if (it == e.end()) {
      std::string names;
      for (const auto& [name, value] : e)
        if (name.find("_t") == std::string::npos) names += (names.empty() ? "" : ", ") + name;
      throw CaseError({{"--error", opt.error, "the reference gives no such error; it gives: " + names}});
    }
    r.points[k].error = it->second;
    if (r.points[k].summary.status == sph::RunStatus::kCompleted && it->second > 0) {
      lp.push_back(std::log(r.points[k].parameter));
      le.push_back(std::log(it->second));
      lw.push_back(std::log(std::max(r.points[k].summary.wall_s, 1e-6)));
    }
    if (opt.run.cancel && opt.run.cancel->load()) break;
  }
  r.order = fit_slope(lp, le);
  r.error_per_wall_slope = fit_slope(lw, le);
  r.csv_path = opt.out_dir + "/study.csv";
  r.svg_path = opt.out_dir + "/study.svg";
  write_study_csv(r, opt, r.csv_path);
  write_study_svg(r, opt, cfgs[0].name, r.svg_path);
  return r;
}

void write_study_csv(const StudyResult& r, const StudyOptions& opt, const std::string& path) {
  std::ofstream f(path);
  f << opt.parameter << ",status,particles,steps,wall_s,particle_steps_per_s," << opt.error << "\n";
  for (const auto& p : r.points) {
    char line[512];
    std::snprintf(line, sizeof line, "%s,%s,%zu,%ld,%.6g,%.6g,%.6g\n", p.value.c_str(),
                  sph::run_status_name(p.summary.status), p.summary.particles, p.summary.steps,
                  p.summary.wall_s, p.summary.particle_steps_per_s, p.error);
    f << line;
  }
  // Rows only, so pandas and spreadsheets read it without options; the fitted slopes go to
  // study.json beside it.
  nlohmann::json j = {{"parameter", opt.parameter},
                      {"error", opt.error},
                      {"observed_order", r.order},
                      {"error_per_wall_slope", r.error_per_wall_slope},
                      {"csv", "study.csv"},
                      {"svg", "study.svg"}};
  std::ofstream(std::filesystem::path(path).parent_path() / "study.json") << j.dump(2) << "\n";
}

namespace {

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

// Decades covering [lo, hi] (both > 0).
void decades(double lo, double hi, double& a, double& b) {
  a = std::floor(std::log10(lo));
  b = std::ceil(std::log10(hi));
  if (b <= a) b = a + 1;
}

}  // namespace

// A log-log chart, error against wall time, one labelled marker per point: what each step in
// resolution buys and costs. Plain SVG, no dependency.
void write_study_svg(const StudyResult& r, const StudyOptions& opt, const std::string& case_name,
                     const std::string& path) {
  std::vector<const StudyPoint*> pts;
  for (const auto& p : r.points)
    if (p.error > 0 && p.summary.wall_s > 0) pts.push_back(&p);
  const double W = 640, H = 440, L = 80, R = 30, T = 50, B = 60;
  double xlo = 1e300, xhi = 0, ylo = 1e300, yhi = 0;
  for (const auto* p : pts) {
    xlo = std::min(xlo, p->summary.wall_s);
    xhi = std::max(xhi, p->summary.wall_s);
    ylo = std::min(ylo, p->error);
    yhi = std::max(yhi, p->error);
  }
  if (pts.empty()) xlo = ylo = 0.1, xhi = yhi = 1;
  double xa, xb, ya, yb;
  decades(xlo, xhi, xa, xb);
  decades(ylo, yhi, ya, yb);
  auto X = [&](double v) { return L + (std::log10(v) - xa) / (xb - xa) * (W - L - R); };
  auto Y = [&](double v) { return H - B - (std::log10(v) - ya) / (yb - ya) * (H - T - B); };
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<text x=\"" << W / 2 << "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">" << case_name << ": "
    << opt.error << " against wall time (observed order " << fmt(r.order) << ")</text>\n";
  // Ticks at 2..9 × 10^d between the decades, so a reader can place a point within one.
  for (double d = xa; d < xb - 1e-9; d += 1)
    for (int m = 2; m <= 9; ++m) {
      const double x = X(m * std::pow(10, d));
      s << "<line x1=\"" << x << "\" y1=\"" << H - B << "\" x2=\"" << x << "\" y2=\"" << H - B - 5 << "\" stroke=\"black\"/>\n";
    }
  for (double d = ya; d < yb - 1e-9; d += 1)
    for (int m = 2; m <= 9; ++m) {
      const double y = Y(m * std::pow(10, d));
      s << "<line x1=\"" << L << "\" y1=\"" << y << "\" x2=\"" << L + 5 << "\" y2=\"" << y << "\" stroke=\"black\"/>\n";
    }
  for (double d = xa; d <= xb + 1e-9; d += 1) {
    const double x = X(std::pow(10, d));
    s << "<line x1=\"" << x << "\" y1=\"" << T << "\" x2=\"" << x << "\" y2=\"" << H - B
      << "\" stroke=\"#ddd\"/>\n<text x=\"" << x << "\" y=\"" << H - B + 18 << "\" text-anchor=\"middle\">1e"
      << int(d) << "</text>\n";
  }
  for (double d = ya; d <= yb + 1e-9; d += 1) {
    const double y = Y(std::pow(10, d));
    s << "<line x1=\"" << L << "\" y1=\"" << y << "\" x2=\"" << W - R << "\" y2=\"" << y
      << "\" stroke=\"#ddd\"/>\n<text x=\"" << L - 8 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">1e" << int(d)
      << "</text>\n";
  }
  s << "<rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << W - L - R << "\" height=\"" << H - T - B
    << "\" fill=\"none\" stroke=\"black\"/>\n";
  s << "<text x=\"" << (L + W - R) / 2 << "\" y=\"" << H - 15 << "\" text-anchor=\"middle\">wall time, s</text>\n";
  s << "<text x=\"18\" y=\"" << (T + H - B) / 2 << "\" text-anchor=\"middle\" transform=\"rotate(-90 18 "
    << (T + H - B) / 2 << ")\">" << opt.error << "</text>\n";
  std::string poly;
  for (const auto* p : pts) poly += fmt(X(p->summary.wall_s)) + "," + fmt(Y(p->error)) + " ";
  s << "<polyline points=\"" << poly << "\" fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"1.5\"/>\n";
  for (const auto* p : pts) {
    const double x = X(p->summary.wall_s), y = Y(p->error);
    // The label stays inside the picture: to the left of a point near the right edge.
    const bool left = x > W - R - 160;
    s << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"4\" fill=\"#1f77b4\"/>\n<text x=\"" << (left ? x - 7 : x + 7)
      << "\" y=\"" << std::max(T + 12, y - 7) << "\" text-anchor=\"" << (left ? "end" : "start") << "\">" << opt.parameter
      << " " << p->value << "</text>\n";
  }
  s << "</svg>\n";
  std::ofstream(path) << s.str();
}

}  // namespace sph::caselib
