#include "sph/caselib/field_label.hpp"

#include <map>
#include <regex>

namespace sph::caselib {
namespace {

// Units of the case's leaf fields, as case.proto documents them.
const std::map<std::string, std::string>& units() {
  static const std::map<std::string, std::string> u = {
      {"velocity", "m/s"},        {"sound_speed", "m/s"},     {"particle_spacing", "m"},
      {"end_time", "s"},          {"output_interval", "s"},   {"fixed_dt", "s"},
      {"density", "kg/m³"},       {"viscosity", "Pa·s"},      {"dynamic_viscosity", "Pa·s"},
      {"kinematic_viscosity", "m²/s"}, {"surface_tension", "N/m"}, {"inclination_deg", "°"},
      {"x", "m"},                 {"y", "m"},                 {"z", "m"},
      {"min", "m"},               {"max", "m"},               {"inlet_x", "m"},
      {"outlet_x", "m"},          {"amplitude", "m"},         {"period", "s"}};
  return u;
}

std::string phase_name(const v1::CaseSpec& c, int phase) {
  if (c.phases_size() == 0) return c.fluid().name();
  return phase >= 0 && phase < c.phases_size() ? c.phases(phase).name() : "";
}

std::string with_unit(const std::string& text, const std::string& leaf) {
  const auto it = units().find(leaf);
  return it == units().end() || it->second.empty() ? text : text + " (" + it->second + ")";
}

}  // namespace

std::string field_label(const v1::CaseSpec& c, const std::string& path) {
  // A parameter, by its name and its unit.
  const std::string name = path.rfind("parameters.", 0) == 0 ? path.substr(11) : path;
  if (const auto p = c.parameters().find(name); p != c.parameters().end())
    return p->second.unit().empty() ? name : name + " (" + p->second.unit() + ")";
  std::smatch m;
  // A block's or an inlet band's velocity: the fluid it carries names it.
  static const std::regex block(R"(fluid_blocks\[(\d+)\]\.velocity\.([xyz]))");
  static const std::regex band(R"(open_boundaries\.inlet\[(\d+)\]\.velocity)");
  if (std::regex_match(path, m, block)) {
    const int i = std::stoi(m[1]);
    const std::string name = i < c.fluid_blocks_size() ? phase_name(c, c.fluid_blocks(i).phase()) : "";
    const std::string what = m[2] == "x" ? "velocity" : "velocity " + m[2].str();
    return (name.empty() ? "block " + m[1].str() : name) + " " + what + " (m/s)";
  }
  if (std::regex_match(path, m, band)) {
    const int i = std::stoi(m[1]);
    const std::string name = i < c.open_boundaries().inlet_size() ? phase_name(c, c.open_boundaries().inlet(i).phase()) : "";
    return (name.empty() ? "inlet band " + m[1].str() : name) + " inlet velocity (m/s)";
  }
  const auto dot = path.find_last_of('.');
  std::string leaf = dot == std::string::npos ? path : path.substr(dot + 1);
  if (const auto b = leaf.find('['); b != std::string::npos) leaf = leaf.substr(0, b);
  if (units().count(leaf) == 0) return path;
  if (dot == std::string::npos) {  // a top-level field: its name in words
    std::string words = leaf;
    for (auto& ch : words)
      if (ch == '_') ch = ' ';
    if (words.size() > 4 && words.substr(words.size() - 4) == " deg") words.resize(words.size() - 4);
    return with_unit(words, leaf);
  }
  return with_unit(path, leaf);
}

}  // namespace sph::caselib
