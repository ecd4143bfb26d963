#include "sph/spec/case_file.hpp"

#include <google/protobuf/util/json_util.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace sph::spec {
namespace {

using nlohmann::json;

// A YAML scalar as JSON: plain true/false, null and numbers become JSON values; quoted scalars
// and everything else stay strings (protobuf's JSON parser accepts numbers for enums not at all
// and strings for numbers too, so this only has to be right for bools and numbers).
json scalar_to_json(const YAML::Node& n) {
  const std::string& s = n.Scalar();
  if (n.Tag() == "!") return s;  // quoted
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  if (s == "null" || s == "~" || s.empty()) return nullptr;
  char* end = nullptr;
  errno = 0;
  const long long i = std::strtoll(s.c_str(), &end, 10);
  if (end && *end == '\0' && errno == 0) return i;
  errno = 0;
  const double d = std::strtod(s.c_str(), &end);
  // Non-finite numbers travel as protobuf JSON's "NaN"/"Infinity" (JSON has no NaN: nlohmann
  // would print null and the field would silently read 0), so validation refuses them by path.
  if (end && *end == '\0' && errno == 0) {
    if (std::isnan(d)) return "NaN";
    if (std::isinf(d)) return d > 0 ? "Infinity" : "-Infinity";
    return d;
  }
  if (s == ".nan" || s == ".NaN" || s == ".NAN") return "NaN";
  if (s == ".inf" || s == ".Inf" || s == ".INF" || s == "+.inf" || s == "+.Inf" || s == "+.INF") return "Infinity";
  if (s == "-.inf" || s == "-.Inf" || s == "-.INF") return "-Infinity";
  return s;
}

json yaml_to_json(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return nullptr;
    case YAML::NodeType::Scalar: return scalar_to_json(n);
    case YAML::NodeType::Sequence: {
      json a = json::array();
      for (const auto& x : n) a.push_back(yaml_to_json(x));
      return a;
    }
    case YAML::NodeType::Map: {
      json o = json::object();
      for (const auto& kv : n) o[kv.first.as<std::string>()] = yaml_to_json(kv.second);
      return o;
    }
    default: return nullptr;
  }
}

v1::CaseSpec from_json(const json& j) {
  v1::CaseSpec c;
  google::protobuf::util::JsonParseOptions opt;
  opt.ignore_unknown_fields = false;
  const auto st = google::protobuf::util::JsonStringToMessage(j.dump(), &c, opt);
  if (!st.ok()) {
    // protobuf says e.g. "fluid.densty: Cannot find field." or "Invalid value for ...".
    std::string msg(st.message());
    std::string path;
    const auto colon = msg.find(": ");
    if (colon != std::string::npos && msg.find(' ') > colon) {
      path = msg.substr(0, colon);
      msg = msg.substr(colon + 2);
    }
    throw CaseError({{path, "", msg}});
  }
  return c;
}

std::string num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace

std::string FieldError::to_string() const {
  std::string s = path.empty() ? "case" : path;
  if (!value.empty()) s += " = " + value;
  return s + ": " + reason;
}

static std::string join(const std::vector<FieldError>& e) {
  std::string s;
  for (const auto& x : e) s += (s.empty() ? "" : "\n") + x.to_string();
  return s;
}

CaseError::CaseError(std::vector<FieldError> errors)
    : std::invalid_argument(join(errors)), errors_(std::move(errors)) {}

v1::CaseSpec parse_case(const std::string& text) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw CaseError({{"", "", "not valid YAML or JSON: line " + std::to_string(e.mark.line + 1) + ", column " +
                                  std::to_string(e.mark.column + 1) + ": " + e.msg}});
  }
  if (!root.IsMap()) throw CaseError({{"", "", "a case must be a map of fields (YAML or a JSON object)"}});
  return from_json(yaml_to_json(root));
}

v1::CaseSpec load_case_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CaseError({{"", path, "cannot open the case file"}});
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_case(ss.str());
}

std::string to_json(const v1::CaseSpec& c) {
  std::string out;
  google::protobuf::util::JsonPrintOptions opt;
  opt.preserve_proto_field_names = true;
  opt.add_whitespace = true;
  (void)google::protobuf::util::MessageToJsonString(c, &out, opt);
  return out;
}

void set_field(v1::CaseSpec& c, const std::string& path, const std::string& value) {
  json j = json::parse(to_json(c));
  json v;
  try {
    v = yaml_to_json(YAML::Load(value));
  } catch (const YAML::Exception&) {
    throw CaseError({{path, value, "not a YAML/JSON value"}});
  }
  // Walk "a.b[2].c", creating objects as needed.
  json* cur = &j;
  std::size_t i = 0;
  while (i < path.size()) {
    std::size_t e = path.find_first_of(".[", i);
    const std::string key = path.substr(i, e == std::string::npos ? std::string::npos : e - i);
    if (!key.empty()) {
      if (cur->is_null()) *cur = json::object();  // a message left at its defaults
      if (!cur->is_object()) throw CaseError({{path, value, "'" + key + "' is not inside a message"}});
      // Accept lowerCamelCase too: the proto name is what to_json prints.
      std::string k = key;
      if (!cur->contains(k)) {
        std::string snake;
        for (char ch : key) {
          if (std::isupper(static_cast<unsigned char>(ch))) snake += '_', snake += char(std::tolower(ch));
          else snake += ch;
        }
        k = snake;
      }
      cur = &(*cur)[k];
    }
    if (e == std::string::npos) break;
    if (path[e] == '[') {
      const std::size_t close = path.find(']', e);
      if (close == std::string::npos) throw CaseError({{path, value, "unclosed ["}});
      const long idx = std::strtol(path.c_str() + e + 1, nullptr, 10);
      if (!cur->is_array()) *cur = json::array();
      while (long(cur->size()) <= idx) cur->push_back(json::object());
      cur = &(*cur)[std::size_t(idx)];
      i = close + 1;
      if (i < path.size() && path[i] == '.') ++i;
    } else {
      i = e + 1;
    }
  }
  *cur = v;
  c = from_json(j);
}

}  // namespace sph::spec
