#include "yaml_check.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <map>

namespace sph::caselib {
namespace {

using google::protobuf::Descriptor;
using google::protobuf::FieldDescriptor;

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) == std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (same ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// The field of `type` nearest to `key` by edits (at most a third of its length, at least 2).
std::string nearest_field(const Descriptor* type, const std::string& key) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, key.size() / 3) + 1;
  for (int i = 0; i < type->field_count(); ++i) {
    const std::string& name = type->field(i)->name();
    const std::size_t d = edit_distance(key, name);
    if (d < best_d) best_d = d, best = name;
  }
  return best;
}

std::string known_fields(const Descriptor* type) {
  std::string s;
  for (int i = 0; i < type->field_count(); ++i) s += (i ? ", " : "") + type->field(i)->name();
  return s;
}

std::string kind_of(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Scalar: return "a single value";
    default: return "nothing";
  }
}

// A scalar that reads as a number the way the JSON conversion reads one (case_file.cpp).
bool reads_as_number(const std::string& s) {
  if (s == ".nan" || s == ".NaN" || s == ".NAN" || s == ".inf" || s == ".Inf" || s == ".INF" || s == "+.inf" ||
      s == "+.Inf" || s == "+.INF" || s == "-.inf" || s == "-.Inf" || s == "-.INF" || s == "NaN" || s == "Infinity" ||
      s == "-Infinity")
    return true;
  char* end = nullptr;
  (void)std::strtod(s.c_str(), &end);
  return !s.empty() && end && *end == '\0';
}

bool is_number_field(const FieldDescriptor* f) {
  const auto t = f->cpp_type();
  return t == FieldDescriptor::CPPTYPE_DOUBLE || t == FieldDescriptor::CPPTYPE_FLOAT ||
         t == FieldDescriptor::CPPTYPE_INT32 || t == FieldDescriptor::CPPTYPE_INT64 ||
         t == FieldDescriptor::CPPTYPE_UINT32 || t == FieldDescriptor::CPPTYPE_UINT64;
}

using google::protobuf::EnumDescriptor;
using google::protobuf::EnumValueDescriptor;

std::string upper(std::string s) {
  for (auto& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// "DensityDiffusionKind" → "DENSITY_DIFFUSION_KIND_": the prefix buf's rules give enum values.
std::string enum_prefix(const EnumDescriptor* e) {
  std::string p;
  for (std::size_t i = 0; i < e->name().size(); ++i) {
    const char c = e->name()[i];
    if (i > 0 && std::isupper(static_cast<unsigned char>(c))) p += '_';
    p += char(std::toupper(static_cast<unsigned char>(c)));
  }
  return p + "_";
}

bool unspecified(const EnumValueDescriptor* v) { return v->number() == 0 && v->name().find("UNSPECIFIED") != std::string::npos; }

// How a case file's text names one of e's values: the value (null: none), and whether as this
// release writes it. Accepted besides the short name: any letter case of it, the wire name, a
// number, and an older release's name, the short name after a shorter form of the prefix
// (SHIFTING_FULL for SHIFTING_MODE_FULL, DENSITY_DIFFUSION_FOURTAKAS, X_MIN for SIDE_X_MIN).
std::pair<const EnumValueDescriptor*, bool> enum_value(const EnumDescriptor* e, const std::string& s) {
  char* end = nullptr;
  const long number = std::strtol(s.c_str(), &end, 10);
  if (!s.empty() && end && *end == '\0') {
    const auto* v = e->FindValueByNumber(int(number));
    return {v && !unspecified(v) ? v : nullptr, false};
  }
  const std::string prefix = enum_prefix(e), u = upper(s);
  for (int i = 0; i < e->value_count(); ++i) {
    const auto* v = e->value(i);
    if (unspecified(v)) continue;
    const std::string short_name = short_enum_name(v), short_upper = upper(short_name);
    if (s == short_name) return {v, true};
    if (u == short_upper || s == v->name()) return {v, false};
    // An older prefix: u = P + short, P a shorter head of the prefix ending at an underscore.
    if (u.size() > short_upper.size() && u.compare(u.size() - short_upper.size(), short_upper.size(), short_upper) == 0) {
      const std::string head = u.substr(0, u.size() - short_upper.size());
      if (!head.empty() && head.back() == '_' && prefix.compare(0, head.size(), head) == 0) return {v, false};
    }
  }
  return {nullptr, false};
}

struct Walker {
  std::vector<FieldError>& errors;
  CaseLocations& where;
  std::map<std::string, std::string>* expressions;
  CaseWarnings* warnings;
  int depth = 0;

  void fail(const YAML::Node& n, const std::string& path, const std::string& value, const std::string& why) {
    FieldError e{path, value, why};
    e.line = n.Mark().line + 1;
    e.column = n.Mark().column + 1;
    errors.push_back(std::move(e));
  }
  void mark(const YAML::Node& n, const std::string& path) {
    if (n.Mark().line >= 0) where.emplace(path, std::make_pair(n.Mark().line + 1, n.Mark().column + 1));
  }

  void message(const YAML::Node& n, const Descriptor* type, const std::string& path) {
    if (++depth > kMaxCaseDepth) return;  // parse_case refuses it by its depth
    if (!n.IsMap()) {
      if (!n.IsNull()) fail(n, path, "", "expected a map of fields (" + type->name() + "), not " + kind_of(n));
      --depth;
      return;
    }
    std::map<std::string, YAML::Mark> seen;  // by field, so `coef_h` and `coefH` are one key
    for (const auto& kv : n) {
      if (!kv.first.IsScalar()) continue;  // parse_case refuses it
      const std::string key = kv.first.Scalar();
      const FieldDescriptor* f = type->FindFieldByName(key);
      if (!f) f = type->FindFieldByCamelcaseName(key);
      const std::string p = path.empty() ? (f ? f->name() : key) : path + "." + (f ? f->name() : key);
      if (duplicate(seen, kv.first, f ? f->name() : key, p)) continue;
      if (!f) {
        const std::string near = nearest_field(type, key);
        fail(kv.first, p, "", near.empty() ? "unknown field; " + type->name() + " has: " + known_fields(type)
                                            : "unknown field; did you mean `" + near + "`?");
        continue;
      }
      mark(kv.first, p);
      field(kv.second, f, p);
    }
    --depth;
  }

  // An expression for the number at `path`: kept, and the node made 0 until it is worked out.
  void expression(const std::string& path, const std::string& text, YAML::Node node) {
    if (!expressions) return fail(node, path, text, "is not a number");
    (*expressions)[path] = text;
    node = 0;
  }

  // YAML requires a map's keys to be unique (YAML 1.2, §3.2.1.1); yaml-cpp keeps both and the
  // conversion would take one silently. The second is refused, with where the first is.
  bool duplicate(std::map<std::string, YAML::Mark>& seen, const YAML::Node& key, const std::string& name,
                 const std::string& path) {
    const auto [at, first] = seen.emplace(name, key.Mark());
    if (first) return false;
    fail(key, path, "", "written twice in one map: first at line " + std::to_string(at->second.line + 1) + ", column " +
                            std::to_string(at->second.column + 1) + " (a key may appear once)");
    return true;
  }

  void field(const YAML::Node& v, const FieldDescriptor* f, const std::string& path) {
    if (v.IsNull()) return;
    if (f->is_map()) {
      if (!v.IsMap()) return fail(v, path, "", "expected a map, not " + kind_of(v));
      std::map<std::string, YAML::Mark> seen;
      const FieldDescriptor* value_field = f->message_type()->map_value();
      for (const auto& kv : v) {
        const std::string p = path + "." + kv.first.Scalar();
        mark(kv.first, p);
        // `U_oil: 0.085` for `U_oil: { value: 0.085 }`: a parameter written as its value alone.
        if (kv.second.IsScalar() && value_field->message_type() == v1::Parameter::descriptor()) {
          YAML::Node entry = kv.second;
          const std::string text = entry.Scalar();
          const YAML::Mark at = entry.Mark();
          entry = YAML::Node(YAML::NodeType::Map);
          entry["value"] = text;
          where.emplace(p + ".value", std::make_pair(at.line + 1, at.column + 1));
          if (!reads_as_number(text)) expression(p + ".value", text, entry["value"]);
          continue;
        }
        if (!duplicate(seen, kv.first, kv.first.Scalar(), p)) single(kv.second, value_field, p);
      }
      return;
    }
    if (f->is_repeated()) {
      if (!v.IsSequence()) return fail(v, path, "", "expected a list, not " + kind_of(v));
      for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string p = path + "[" + std::to_string(i) + "]";
        mark(v[i], p);
        single(v[i], f, p);
      }
      return;
    }
    single(v, f, path);
  }

  // One value of field f (an item, for a list).
  void single(const YAML::Node& v, const FieldDescriptor* f, const std::string& path) {
    if (f->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) return message(v, f->message_type(), path);
    if (!v.IsScalar()) return fail(v, path, "", std::string("expected a single value (") + f->cpp_type_name() + "), not " + kind_of(v));
    const std::string& s = v.Scalar();
    if (f->cpp_type() == FieldDescriptor::CPPTYPE_ENUM) {
      bool canonical = false;
      std::string why;
      const auto* value = enum_named(f->enum_type(), s, &canonical, &why);
      if (value) {
        if (!canonical && warnings) {
          CaseWarning w{{path, s, "an older name; write " + short_enum_name(value) + " (sphctl upgrade rewrites the file)"},
                        short_enum_name(value)};
          w.at.line = v.Mark().line + 1;
          w.at.column = v.Mark().column + 1;
          warnings->push_back(std::move(w));
        }
        YAML::Node node = v;
        node = value->name();  // the wire name, for the JSON conversion
        return;
      }
      return fail(v, path, s, why);
    }
    if (is_number_field(f) && !reads_as_number(s)) {
      if (!expressions) return fail(v, path, s, "is not a number");
      YAML::Node node = v;
      return expression(path, s, node);
    }
    if (f->cpp_type() == FieldDescriptor::CPPTYPE_BOOL && s != "true" && s != "false" && s != "True" && s != "False" &&
        s != "TRUE" && s != "FALSE")
      return fail(v, path, s, "expected true or false");
  }
};

}  // namespace

std::string short_enum_name(const google::protobuf::EnumValueDescriptor* v) {
  const std::string prefix = enum_prefix(v->type());
  std::string n = v->name().rfind(prefix, 0) == 0 ? v->name().substr(prefix.size()) : v->name();
  for (auto& c : n) c = char(std::tolower(static_cast<unsigned char>(c)));
  return n;
}

const EnumValueDescriptor* enum_named(const EnumDescriptor* e, const std::string& s, bool* canonical, std::string* why) {
  const auto [value, exact] = enum_value(e, s);
  if (canonical) *canonical = exact;
  if (value) return value;
  if (why) {
    std::string names, nearest;
    double best = 1e9;
    const std::string asked = [&] {  // the name without a prefix the user may have copied
      std::string a = s;
      for (auto& c : a) c = char(std::tolower(static_cast<unsigned char>(c)));
      std::string p = enum_prefix(e);
      for (auto& c : p) c = char(std::tolower(static_cast<unsigned char>(c)));
      return a.rfind(p, 0) == 0 ? a.substr(p.size()) : a;
    }();
    for (int i = 0; i < e->value_count(); ++i) {
      if (unspecified(e->value(i))) continue;
      const std::string n = short_enum_name(e->value(i));
      names += (names.empty() ? "" : ", ") + n;
      // A name it starts (wendland for wendland_c2) first, then the fewest edits.
      const double d = !asked.empty() && n.rfind(asked, 0) == 0 ? 0.5 : double(edit_distance(asked, n));
      if (d < best) best = d, nearest = n;
    }
    if (best > double(std::max<std::size_t>(2, asked.size() / 3))) nearest.clear();
    *why = "is not one of " + names + (nearest.empty() ? "" : "; did you mean " + nearest + "?");
  }
  return nullptr;
}

void check_yaml(const YAML::Node& node, const Descriptor* type, const std::string& path, std::vector<FieldError>& errors,
                CaseLocations& where, std::map<std::string, std::string>* expressions, CaseWarnings* warnings) {
  Walker w{errors, where, expressions, warnings};
  w.message(node, type, path);
}

}  // namespace sph::caselib
