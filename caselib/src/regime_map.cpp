#include "sph/caselib/regime_map.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "sph/caselib/case_file.hpp"

namespace sph::caselib {
namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string xml(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else o += c;
  }
  return o;
}

std::string fmt(double v) {
  std::ostringstream o;
  o.precision(4);
  o << v;
  return o.str();
}

}  // namespace

std::string regime_colour(const std::string& regime) {
  static const std::map<std::string, std::string> colours = {
      {"stratified_smooth", "#1f77b4"}, {"stratified_wavy", "#17becf"}, {"dispersed", "#d62728"},
      {"dual_continuous", "#9467bd"},   {"slug", "#ff7f0e"},            {"annular", "#2ca02c"}};
  const auto it = colours.find(regime);
  return it == colours.end() ? "#7f7f7f" : it->second;
}

ReferenceMap read_reference_map(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CaseError({{"", "", "cannot read the reference map " + path}});
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw CaseError({{"", "", path + ": not JSON: " + e.what()}});
  }
  const auto bad = [&](const std::string& field, const std::string& value, const std::string& why) {
    return CaseError({{field, value, why + " (" + path + ")"}});
  };
  if (!j.is_object()) throw bad("", "", "a reference map is an object: {\"name\": ..., \"lines\": [...]}");
  ReferenceMap m;
  if (j.contains("name")) {
    if (!j["name"].is_string()) throw bad("name", j["name"].dump(), "must be a string");
    m.name = j["name"];
  }
  if (!j.contains("lines") || !j["lines"].is_array() || j["lines"].empty())
    throw bad("lines", j.contains("lines") ? j["lines"].dump().substr(0, 40) : "", "must be a list of one or more lines");
  for (std::size_t k = 0; k < j["lines"].size(); ++k) {
    const auto& l = j["lines"][k];
    const std::string at = "lines[" + std::to_string(k) + "]";
    if (!l.is_object()) throw bad(at, l.dump().substr(0, 40), "must be {\"label\": ..., \"points\": [[x, y], ...]}");
    ReferenceMap::Line line;
    if (l.contains("label")) {
      if (!l["label"].is_string()) throw bad(at + ".label", l["label"].dump(), "must be a string");
      line.label = l["label"];
    }
    if (!l.contains("points") || !l["points"].is_array() || l["points"].size() < 2)
      throw bad(at + ".points", l.contains("points") ? l["points"].dump().substr(0, 40) : "", "must hold two or more [x, y] pairs");
    for (std::size_t p = 0; p < l["points"].size(); ++p) {
      const auto& xy = l["points"][p];
      const std::string pat = at + ".points[" + std::to_string(p) + "]";
      if (!xy.is_array() || xy.size() != 2 || !xy[0].is_number() || !xy[1].is_number())
        throw bad(pat, xy.dump().substr(0, 40), "must be [x, y], two numbers");
      const double x = xy[0], y = xy[1];
      if (!std::isfinite(x) || !std::isfinite(y)) throw bad(pat, xy.dump(), "must be finite");
      line.points.push_back({x, y});
    }
    m.lines.push_back(std::move(line));
  }
  return m;
}

void write_regime_map_csv(const std::vector<RegimePoint>& points, const RegimeMapAxes& axes, const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << csv_field(axes.x_path) << "," << csv_field(axes.y_path) << ",job,state,regime,reason\n";
  for (const auto& p : points)
    f << fmt(p.x) << "," << fmt(p.y) << "," << p.job_id << "," << p.state << "," << p.regime << ","
      << csv_field(p.reason) << "\n";
}

void write_regime_map_svg(const std::vector<RegimePoint>& points, const RegimeMapAxes& axes, const std::string& title,
                          const std::string& path, const ReferenceMap* reference) {
  const double W = 640, H = 480, L = 80, R = 190, T = 40, B = 60;
  // What the axes must hold: the points, and the reference's lines.
  std::vector<std::array<double, 2>> span;
  for (const auto& p : points) span.push_back({p.x, p.y});
  if (reference)
    for (const auto& l : reference->lines) span.insert(span.end(), l.points.begin(), l.points.end());
  bool log = axes.log_scale;
  for (const auto& [x, y] : span) log = log && x > 0 && y > 0;
  auto tr = [&](double v) { return log ? std::log10(v) : v; };
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& [x, y] : span) {
    x0 = std::min(x0, tr(x)), x1 = std::max(x1, tr(x));
    y0 = std::min(y0, tr(y)), y1 = std::max(y1, tr(y));
  }
  if (span.empty()) x0 = y0 = 0, x1 = y1 = 1;
  const double px = std::max(0.1 * (x1 - x0), log ? 0.1 : 0.05 * std::max(1e-12, std::abs(x1)));
  const double py = std::max(0.1 * (y1 - y0), log ? 0.1 : 0.05 * std::max(1e-12, std::abs(y1)));
  x0 -= px, x1 += px, y0 -= py, y1 += py;
  auto X = [&](double v) { return L + (tr(v) - x0) / (x1 - x0) * (W - L - R); };
  auto Y = [&](double v) { return H - B - (tr(v) - y0) / (y1 - y0) * (H - T - B); };
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  f << "<text x=\"" << L << "\" y=\"24\" font-size=\"14\">" << xml(title) << "</text>\n";
  f << "<rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << W - L - R << "\" height=\"" << H - T - B
    << "\" fill=\"none\" stroke=\"black\"/>\n";
  // Ticks at each decade (log) or at five even steps (linear).
  auto ticks = [&](double lo, double hi) {
    std::vector<double> t;
    if (log) {
      for (int e = int(std::floor(lo)); e <= int(std::ceil(hi)); ++e)
        for (double m : {1.0, 2.0, 5.0})
          if (std::log10(m) + e >= lo && std::log10(m) + e <= hi) t.push_back(m * std::pow(10.0, e));
    } else {
      for (int k = 0; k <= 5; ++k) t.push_back(lo + k * (hi - lo) / 5);
    }
    return t;
  };
  for (double v : ticks(x0, x1))
    f << "<line x1=\"" << X(v) << "\" x2=\"" << X(v) << "\" y1=\"" << H - B << "\" y2=\"" << H - B + 5
      << "\" stroke=\"black\"/><text x=\"" << X(v) << "\" y=\"" << H - B + 18 << "\" text-anchor=\"middle\">" << fmt(v)
      << "</text>\n";
  for (double v : ticks(y0, y1))
    f << "<line x1=\"" << L - 5 << "\" x2=\"" << L << "\" y1=\"" << Y(v) << "\" y2=\"" << Y(v)
      << "\" stroke=\"black\"/><text x=\"" << L - 8 << "\" y=\"" << Y(v) + 4 << "\" text-anchor=\"end\">" << fmt(v)
      << "</text>\n";
  f << "<text x=\"" << (L + W - R) / 2 << "\" y=\"" << H - 15 << "\" text-anchor=\"middle\">"
    << xml(axes.x_label.empty() ? axes.x_path : axes.x_label) << "</text>\n";
  f << "<text transform=\"translate(20," << (T + H - B) / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
    << xml(axes.y_label.empty() ? axes.y_path : axes.y_label) << "</text>\n";
  if (reference)
    for (const auto& l : reference->lines) {
      f << "<polyline fill=\"none\" stroke=\"#555\" stroke-width=\"1.5\" stroke-dasharray=\"6 4\" points=\"";
      for (const auto& [x, y] : l.points) f << X(x) << "," << Y(y) << " ";
      f << "\"><title>" << xml(reference->name + ": " + l.label) << "</title></polyline>\n";
      const auto& [xe, ye] = l.points.back();
      f << "<text x=\"" << X(xe) + 4 << "\" y=\"" << Y(ye) - 4 << "\" fill=\"#555\" font-size=\"11\">" << xml(l.label)
        << "</text>\n";
    }
  std::set<std::string> present;
  for (const auto& p : points) {
    const bool labelled = !p.regime.empty() && p.state == "completed";
    const std::string c = regime_colour(p.regime);
    f << "<circle cx=\"" << X(p.x) << "\" cy=\"" << Y(p.y) << "\" r=\"7\" fill=\"" << (labelled ? c : "none")
      << "\" stroke=\"" << c << "\" stroke-width=\"2\"><title>" << xml(p.job_id + ": " + p.state + " " + p.regime + " — " + p.reason)
      << "</title></circle>\n";
    present.insert(labelled ? p.regime : "(" + p.state + ")");
  }
  double ly = T + 10;
  for (const auto& r : present) {
    const bool hollow = !r.empty() && r[0] == '(';
    f << "<circle cx=\"" << W - R + 20 << "\" cy=\"" << ly << "\" r=\"6\" fill=\"" << (hollow ? "none" : regime_colour(r))
      << "\" stroke=\"" << regime_colour(r) << "\" stroke-width=\"2\"/><text x=\"" << W - R + 32 << "\" y=\"" << ly + 4
      << "\">" << xml(r) << "</text>\n";
    ly += 20;
  }
  if (reference) {
    f << "<line x1=\"" << W - R + 12 << "\" x2=\"" << W - R + 28 << "\" y1=\"" << ly << "\" y2=\"" << ly
      << "\" stroke=\"#555\" stroke-width=\"1.5\" stroke-dasharray=\"6 4\"/><text x=\"" << W - R + 32 << "\" y=\"" << ly + 4
      << "\">" << xml(reference->name.empty() ? "reference" : reference->name) << "</text>\n";
  }
  f << "</svg>\n";
}

}  // namespace sph::caselib
