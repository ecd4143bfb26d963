#include "sph/caselib/case_file.hpp"

#include "expressions.hpp"
#include "field_rules.hpp"
#include "yaml_check.hpp"

#include <google/protobuf/util/json_util.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

namespace sph::caselib {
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
  // Beyond the range of a double (1e999) is an infinity, refused as such; under it (1e-999), 0.
  if (end && *end == '\0' && (errno == 0 || errno == ERANGE)) {
    if (std::isnan(d)) return "NaN";
    if (std::isinf(d)) return d > 0 ? "Infinity" : "-Infinity";
    return d;
  }
  if (s == ".nan" || s == ".NaN" || s == ".NAN") return "NaN";
  if (s == ".inf" || s == ".Inf" || s == ".INF" || s == "+.inf" || s == "+.Inf" || s == "+.INF") return "Infinity";
  if (s == "-.inf" || s == "-.Inf" || s == "-.INF") return "-Infinity";
  return s;
}

// A YAML document's aliases share nodes, so a 1 KB file can name 10^9 of them ("billion
// laughs"), and an alias inside its own anchor (`x: &x {y: *x}`) is a cycle. The expansion into
// JSON counts what it makes and how deep it goes, and stops at the limits in case_file.hpp.
struct ExpansionBudget {
  std::size_t nodes = 0;
};

json yaml_to_json(const YAML::Node& n, ExpansionBudget& budget, int depth = 0) {
  if (++budget.nodes > kMaxCaseNodes)
    throw CaseError({{"", "", "expands to more than " + std::to_string(kMaxCaseNodes) +
                                  " values (YAML aliases repeated over and over?)"}});
  if (depth > kMaxCaseDepth)
    throw CaseError({{"", "", "nests deeper than " + std::to_string(kMaxCaseDepth) +
                                  " levels (an alias inside its own anchor?)"}});
  switch (n.Type()) {
    case YAML::NodeType::Null: return nullptr;
    case YAML::NodeType::Scalar: return scalar_to_json(n);
    case YAML::NodeType::Sequence: {
      json a = json::array();
      for (const auto& x : n) a.push_back(yaml_to_json(x, budget, depth + 1));
      return a;
    }
    case YAML::NodeType::Map: {
      json o = json::object();
      for (const auto& kv : n) {
        if (!kv.first.IsScalar()) throw CaseError({{"", "", "a map key must be a plain name, not a list or a map"}});
        o[kv.first.Scalar()] = yaml_to_json(kv.second, budget, depth + 1);
      }
      return o;
    }
    default: return nullptr;
  }
}

YAML::Node load_yaml(const std::string& text, const std::string& path_for_errors) {
  if (text.size() > kMaxCaseBytes)
    throw CaseError({{path_for_errors, "", "is " + std::to_string(text.size()) + " bytes; at most " +
                                               std::to_string(kMaxCaseBytes) + " are read"}});
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    FieldError f{path_for_errors, "", "not valid YAML or JSON: " + e.msg};
    f.line = e.mark.line + 1;
    f.column = e.mark.column + 1;
    throw CaseError({f});
  }
}

// YAML or JSON text to JSON, within the limits (parse errors name their line and column).
json text_to_json(const std::string& text, const std::string& path_for_errors) {
  const YAML::Node root = load_yaml(text, path_for_errors);
  ExpansionBudget budget;
  return yaml_to_json(root, budget);
}

v1::CaseSpec from_json(const json& j) {
  v1::CaseSpec c;
  google::protobuf::util::JsonParseOptions opt;
  opt.ignore_unknown_fields = false;
  const auto st = google::protobuf::util::JsonStringToMessage(j.dump(), &c, opt);
  if (!st.ok()) {
    // protobuf says e.g. "(fluid.density): invalid value "abc" for type TYPE_DOUBLE": said in the
    // case's words, without protobuf's type names.
    std::string msg(st.message());
    std::string path, value;
    const auto colon = msg.find(": ");
    if (colon != std::string::npos && msg.find(' ') > colon) {
      path = msg.substr(0, colon);
      msg = msg.substr(colon + 2);
    }
    if (path.size() > 2 && path.front() == '(' && path.back() == ')') path = path.substr(1, path.size() - 2);
    static const std::regex invalid(R"(invalid value (.*) for type (\S+))");
    std::smatch m;
    if (std::regex_search(msg, m, invalid)) {
      value = m[1].str();
      if (value.size() >= 2 && value.front() == '"' && value.back() == '"') value = value.substr(1, value.size() - 2);
      const std::string type = m[2].str();
      msg = type.find("DOUBLE") != std::string::npos || type.find("FLOAT") != std::string::npos ? "is not a number"
            : type.find("INT") != std::string::npos ? "is not a whole number in the field's range"
            : type.find("BOOL") != std::string::npos ? "is not true or false"
            : type.find("STRING") != std::string::npos ? "is not text"
                                                        : "is not a value this field takes";
    }
    throw CaseError({{path, value, msg}});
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
  std::string s = line > 0 ? "line " + std::to_string(line) + ", column " + std::to_string(column) + ": " : "";
  s += path.empty() ? "case" : path;
  if (!value.empty()) s += " = " + value;
  return s + ": " + reason;
}

std::string clamp_echo(std::string s, std::size_t limit) {
  if (s.size() <= limit) return s;
  const std::size_t n = s.size();
  s.resize(limit);
  // Not in the middle of a UTF-8 sequence.
  while (!s.empty() && (static_cast<unsigned char>(s.back()) & 0xC0) == 0x80) s.pop_back();
  if (!s.empty() && (static_cast<unsigned char>(s.back()) & 0x80)) s.pop_back();
  return s + "... (" + std::to_string(n) + " bytes)";
}

namespace {

std::vector<FieldError> clamped(std::vector<FieldError> errors) {
  for (auto& e : errors) {
    e.path = clamp_echo(std::move(e.path), kMaxEchoedChars);
    e.value = clamp_echo(std::move(e.value), kMaxEchoedChars);
    e.reason = clamp_echo(std::move(e.reason), 4 * kMaxEchoedChars);
  }
  return errors;
}

}  // namespace

static std::string join(const std::vector<FieldError>& e) {
  std::string s;
  for (const auto& x : e) s += (s.empty() ? "" : "\n") + x.to_string();
  return s;
}

CaseError::CaseError(std::vector<FieldError> errors)
    : std::invalid_argument(join(clamped(errors))), errors_(clamped(std::move(errors))) {}

std::string CaseWarning::to_string() const { return "warning: " + at.to_string(); }

v1::CaseSpec parse_case(const std::string& text, CaseLocations* where, CaseWarnings* warnings) {
  const YAML::Node yaml = load_yaml(text, "");
  ExpansionBudget budget;
  if (!yaml_to_json(yaml, budget).is_object())  // first: it bounds what the check below walks
    throw CaseError({{"", "", "a case must be a map of fields (YAML or a JSON object)"}});
  std::vector<FieldError> errors;
  CaseLocations places;
  std::map<std::string, std::string> expressions;
  check_yaml(yaml, v1::CaseSpec::descriptor(), "", errors, places, &expressions, warnings);
  if (!errors.empty()) throw CaseError(std::move(errors));
  try {
    ExpansionBudget again;
    const json root = yaml_to_json(yaml, again);  // the tree as the check left it: expressions at 0
    v1::CaseSpec c = from_json(root);
    c.mutable_expressions()->insert(expressions.begin(), expressions.end());
    try {
      resolve_expressions(c);
    } catch (const CaseError& e) {
      // With each field's own rules, so that one report holds every error of the file (the
      // fields an expression failed to give are left out: they are 0 here).
      auto all = e.errors();
      std::vector<FieldError> rules;
      check_field_rules(c, "", rules);
      for (auto& r : rules)
        if (std::none_of(all.begin(), all.end(), [&](const FieldError& x) { return x.path == r.path; })) all.push_back(r);
      throw CaseError(std::move(all));
    }
    if (where) *where = std::move(places);
    return c;
  } catch (const CaseError& e) {
    auto located = e.errors();
    locate(located, places);
    throw CaseError(std::move(located));
  }
}

void locate(std::vector<FieldError>& errors, const CaseLocations& where) {
  for (auto& e : errors) {
    if (e.line > 0) continue;
    // "a.b[2].c" → "a.b[2].c", "a.b[2]", "a.b", "a": the first one written in the file.
    for (std::string p = e.path; !p.empty();) {
      if (const auto it = where.find(p); it != where.end()) {
        e.line = it->second.first;
        e.column = it->second.second;
        break;
      }
      const auto cut = p.find_last_of(".[");
      p = cut == std::string::npos ? "" : p.substr(0, cut);
    }
  }
}

v1::CaseSpec load_case_file(const std::string& path, CaseLocations* where, CaseWarnings* warnings) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxCaseBytes)
    throw CaseError({{"", path, "the case file is " + std::to_string(size) + " bytes; at most " +
                                    std::to_string(kMaxCaseBytes) + " are read"}});
  std::ifstream in(path);
  if (!in) throw CaseError({{"", path, "cannot open the case file"}});
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_case(ss.str(), where, warnings);
}

std::string upgraded_case_text(const std::string& text, const CaseWarnings& warnings) {
  // Each line's start, to turn a (line, column) into an offset.
  std::vector<std::size_t> starts{0};
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') starts.push_back(i + 1);
  std::vector<std::pair<std::size_t, const CaseWarning*>> at;
  for (const auto& w : warnings)
    if (w.at.line >= 1 && std::size_t(w.at.line) <= starts.size())
      at.emplace_back(starts[std::size_t(w.at.line) - 1] + std::size_t(w.at.column) - 1, &w);
  std::sort(at.begin(), at.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::string out = text;
  for (const auto& [offset, w] : at) {  // from the end, so earlier offsets stay right
    std::size_t length = w->at.value.size();
    if (offset < out.size() && (out[offset] == '"' || out[offset] == '\'')) length += 2;  // a quoted name
    if (offset + length <= out.size()) out.replace(offset, length, w->write);
  }
  // The version, after the file's leading comments (or in place of an older one).
  static const std::regex version(R"(^case_format:[^\n]*)", std::regex_constants::ECMAScript | std::regex_constants::multiline);
  const std::string line = "case_format: " + std::to_string(kCaseFormat);
  if (std::regex_search(out, version)) return std::regex_replace(out, version, line);
  std::size_t pos = 0;
  while (pos < out.size() && out[pos] == '#') {
    const std::size_t nl = out.find('\n', pos);
    pos = nl == std::string::npos ? out.size() : nl + 1;
  }
  return out.substr(0, pos) + line + "\n" + out.substr(pos);
}

std::string to_json(const v1::CaseSpec& c) {
  std::string out;
  google::protobuf::util::JsonPrintOptions opt;
  opt.preserve_proto_field_names = true;
  opt.add_whitespace = true;
  (void)google::protobuf::util::MessageToJsonString(c, &out, opt);
  return out;
}

namespace {

// One step of an override's path: a field name, or a list index.
struct PathStep {
  std::string key;    // "" for an index
  std::size_t index = 0;
  std::string part;   // an index given as a part's name: fluid_blocks[oil_pipe]
};

// "a.b[2].c" → a, b, [2], c. Names are protobuf identifiers (lowerCamelCase or snake_case);
// indices are plain decimal numbers, so "-1", "1e3" or a 300-million-element list are refused
// here rather than walked.
std::vector<PathStep> parse_path(const std::string& path, const std::string& value) {
  auto bad = [&](const std::string& why) { return CaseError({{path, value, why}}); };
  if (path.empty()) throw bad("the path is empty");
  if (path.size() > kMaxPathLength)
    throw bad("the path is " + std::to_string(path.size()) + " characters; at most " +
              std::to_string(kMaxPathLength));
  std::vector<PathStep> steps;
  std::size_t i = 0;
  while (i < path.size()) {
    if (steps.size() >= kMaxPathSteps) throw bad("more than " + std::to_string(kMaxPathSteps) + " steps");
    if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos) throw bad("unclosed [");
      const std::string digits = path.substr(i + 1, close - i - 1);
      const bool name = !digits.empty() && (std::isalpha(static_cast<unsigned char>(digits[0])) || digits[0] == '_') &&
                        std::all_of(digits.begin(), digits.end(), [](unsigned char ch) { return std::isalnum(ch) || ch == '_'; });
      if (!name && (digits.empty() || digits.size() > 6 ||
                    !std::all_of(digits.begin(), digits.end(), [](unsigned char ch) { return std::isdigit(ch); })))
        throw bad("[" + digits + "]: a list index is a whole number from 0 (at most 6 digits) or a part's name");
      if (steps.empty()) throw bad("the path starts with an index; name the list first");
      steps.push_back(name ? PathStep{"", 0, digits} : PathStep{"", std::size_t(std::stoul(digits)), ""});
      i = close + 1;
      if (i < path.size() && path[i] != '.' && path[i] != '[') throw bad("expected '.' or '[' after ']'");
      if (i < path.size() && path[i] == '.') ++i;
      if (i == path.size() && path.back() == '.') throw bad("the path ends with '.'");
      continue;
    }
    const std::size_t e = path.find_first_of(".[", i);
    const std::string key = path.substr(i, e == std::string::npos ? std::string::npos : e - i);
    const bool ident = !key.empty() && (std::isalpha(static_cast<unsigned char>(key[0])) || key[0] == '_') &&
                       std::all_of(key.begin(), key.end(),
                                   [](unsigned char ch) { return std::isalnum(ch) || ch == '_'; });
    if (!ident) throw bad("'" + key + "' is not a field name (letters, digits and '_')");
    steps.push_back({key, 0});
    if (e == std::string::npos) break;
    i = path[e] == '.' ? e + 1 : e;
    if (path[e] == '.' && i == path.size()) throw bad("the path ends with '.'");
  }
  return steps;
}

// lowerCamelCase → snake_case: the proto name is what to_json prints.
std::string snake_case(const std::string& key) {
  std::string snake;
  for (char ch : key) {
    if (std::isupper(static_cast<unsigned char>(ch))) snake += '_', snake += char(std::tolower(ch));
    else snake += ch;
  }
  return snake;
}

}  // namespace

namespace {

// The field a path's steps end at (keys in either spelling), or null.
const google::protobuf::FieldDescriptor* field_at(const std::vector<PathStep>& steps) {
  const google::protobuf::Descriptor* d = v1::CaseSpec::descriptor();
  const google::protobuf::FieldDescriptor* f = nullptr;
  for (const PathStep& s : steps) {
    if (s.key.empty()) continue;
    if (!d) return nullptr;
    f = d->FindFieldByName(s.key);
    if (!f) f = d->FindFieldByName(snake_case(s.key));
    if (!f) return nullptr;
    d = f->message_type();
    if (f->is_map()) d = f->message_type()->map_value()->message_type();
  }
  return f;
}

bool is_number(const google::protobuf::FieldDescriptor* f) {
  using F = google::protobuf::FieldDescriptor;
  const auto t = f ? f->cpp_type() : F::CPPTYPE_STRING;
  return t == F::CPPTYPE_DOUBLE || t == F::CPPTYPE_FLOAT || t == F::CPPTYPE_INT32 || t == F::CPPTYPE_INT64 ||
         t == F::CPPTYPE_UINT32 || t == F::CPPTYPE_UINT64;
}

std::string names_of(const json& list) {
  std::string s;
  for (const auto& x : list)
    if (x.is_object() && x.contains("name") && x["name"].is_string()) s += (s.empty() ? "" : ", ") + x["name"].get<std::string>();
  return s.empty() ? "none is named" : "its names: " + s;
}

}  // namespace

void set_field(v1::CaseSpec& c, const std::string& path, const std::string& value) {
  if (value.size() > kMaxOverrideBytes)
    throw CaseError({{path, "", "the value is " + std::to_string(value.size()) + " bytes; at most " +
                                    std::to_string(kMaxOverrideBytes)}});
  std::vector<PathStep> steps = parse_path(path, value);
  // A parameter by its bare name (U_oil, as sweeps write it) or as parameters.U_oil: its value.
  const bool field_name = v1::CaseSpec::descriptor()->FindFieldByName(steps[0].key) ||
                          v1::CaseSpec::descriptor()->FindFieldByName(snake_case(steps[0].key));
  if (!field_name && steps.size() == 1) {
    if (!c.parameters().count(steps[0].key)) {
      std::string known;
      for (const auto& [n, p] : c.parameters()) known += (known.empty() ? "" : ", ") + n;
      throw CaseError({{path, value, "neither a field of the case nor one of its parameters (" +
                                         (known.empty() ? std::string("it declares none") : "they are " + known) + ")"}});
    }
    steps = {{"parameters", 0, ""}, {steps[0].key, 0, ""}};
  }
  if (steps.size() == 2 && steps[0].key == "parameters" && !steps[1].key.empty()) steps.push_back({"value", 0, ""});
  json j = json::parse(to_json(c));
  json v = text_to_json(value, path);
  // Enum values by any name a case file may use (wendland_c2, KERNEL_WENDLAND_C2, ...), one or a list.
  if (const auto* f = field_at(steps); f && f->cpp_type() == google::protobuf::FieldDescriptor::CPPTYPE_ENUM) {
    const auto name = [&](json& x) {
      if (!x.is_string()) return;
      std::string why;
      const auto* e = enum_named(f->enum_type(), x.get<std::string>(), nullptr, &why);
      if (!e) throw CaseError({{path, x.get<std::string>(), why}});
      x = e->name();
    };
    if (v.is_array()) for (auto& x : v) name(x);
    else name(v);
  }
  // Text for a number field is an expression of the parameters, worked out below.
  const bool expression = v.is_string() && is_number(field_at(steps)) && v != "NaN" && v != "Infinity" && v != "-Infinity";
  // Walk the steps, creating messages left at their defaults; an index may name an existing item,
  // the one just past the end (which appends it), or an item by its name.
  json* cur = &j;
  std::string canonical;  // the path as CaseSpec.expressions keys it: proto names, numeric indices
  for (const PathStep& s : steps) {
    if (!s.key.empty()) {
      if (cur->is_null()) *cur = json::object();
      if (!cur->is_object()) throw CaseError({{path, value, "'" + s.key + "' is not inside a message"}});
      const std::string k = cur->contains(s.key) ? s.key : snake_case(s.key);
      canonical += (canonical.empty() ? "" : ".") + k;
      cur = &(*cur)[k];
      continue;
    }
    if (cur->is_null()) *cur = json::array();
    if (!cur->is_array()) throw CaseError({{path, value, "[" + (s.part.empty() ? std::to_string(s.index) : s.part) + "]: the field is not a list"}});
    std::size_t index = s.index;
    if (!s.part.empty()) {
      const auto it = std::find_if(cur->begin(), cur->end(), [&](const json& x) {
        return x.is_object() && x.contains("name") && x["name"] == s.part;
      });
      if (it == cur->end()) throw CaseError({{path, value, "[" + s.part + "]: no item of that name (" + names_of(*cur) + ")"}});
      index = std::size_t(it - cur->begin());
    }
    if (index > cur->size())
      throw CaseError({{path, value, "[" + std::to_string(index) + "]: the list has " + std::to_string(cur->size()) +
                                         " items; an index may name one of them or the next (" +
                                         std::to_string(cur->size()) + ") to add one"}});
    if (index == cur->size()) cur->push_back(json::object());
    canonical += "[" + std::to_string(index) + "]";
    cur = &(*cur)[index];
  }
  *cur = expression ? json(0) : v;
  c = from_json(j);
  // What is set now replaces an expression the case had there.
  c.mutable_expressions()->erase(canonical);
  if (expression) (*c.mutable_expressions())[canonical] = v.get<std::string>();
  resolve_expressions(c);
}

}  // namespace sph::caselib
