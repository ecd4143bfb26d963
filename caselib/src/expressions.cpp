#include "expressions.hpp"

#include <muParser.h>

#include <cmath>
#include <map>
#include <regex>
#include <sstream>
#include <set>

namespace sph::caselib {
namespace {

using google::protobuf::FieldDescriptor;
using google::protobuf::Message;

std::string number_text(double v) {
  std::ostringstream o;
  o.precision(10);
  o << v;
  return o.str();
}

// The names muparser gives a meaning of its own (its functions and constants).
const std::set<std::string>& reserved_names() {
  static const std::set<std::string> names = {"sin",  "cos",  "tan",  "asin", "acos", "atan", "sinh", "cosh",
                                              "tanh", "asinh", "acosh", "atanh", "log2", "log10", "log", "ln",
                                              "exp",  "sqrt", "sign", "rint", "abs",  "min",  "max",  "sum",
                                              "avg",  "_pi",  "_e"};
  return names;
}

// One expression, with every parameter known so far as a variable.
struct Evaluation {
  double value = 0;
  std::string unknown;  // the first name that is not a known variable
  std::string error;    // muparser's own words for any other failure
};

Evaluation evaluate(const std::string& text, const std::map<std::string, double>& known) {
  Evaluation out;
  std::map<std::string, double> vars = known;  // muparser keeps pointers to these
  mu::Parser p;
  try {
    for (auto& [name, v] : vars) p.DefineVar(name, &v);
    p.SetExpr(text);
    out.value = p.Eval();
  } catch (const mu::Parser::exception_type& e) {
    if (e.GetCode() == mu::ecUNASSIGNABLE_TOKEN) out.unknown = e.GetToken();
    else out.error = e.GetMsg();
  }
  return out;
}

std::string known_list(const std::map<std::string, double>& known) {
  std::string s;
  for (const auto& [name, v] : known) s += (s.empty() ? "" : ", ") + name;
  return s.empty() ? "the case declares none" : "the parameters are " + s;
}

// Why an expression's unknown name fails: text where a number belongs, in a case without
// parameters, is most likely a typo for a number.
std::string unknown_name(const std::string& name, const std::map<std::string, double>& known) {
  if (known.empty()) return "is not a number, nor an expression of the case's parameters ('" + name + "': it declares none)";
  return "unknown name '" + name + "' (" + known_list(known) + ")";
}

// "a.b[2].c" → {"a", "b", 2, "c"}: names, and the indices after them (-1: none).
struct Step {
  std::string name;
  long index = -1;
};

std::vector<Step> parse_steps(const std::string& path) {
  std::vector<Step> steps;
  std::size_t i = 0;
  while (i < path.size()) {
    const std::size_t end = path.find_first_of(".[", i);
    steps.push_back({path.substr(i, end - i)});
    i = end;
    while (i != std::string::npos && i < path.size() && path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos) return {};
      steps.push_back({"", std::strtol(path.c_str() + i + 1, nullptr, 10)});
      i = close + 1;
    }
    if (i == std::string::npos) break;
    if (i < path.size() && path[i] == '.') ++i;
  }
  return steps;
}

}  // namespace

bool valid_parameter_name(const std::string& name) {
  static const std::regex form("[A-Za-z][A-Za-z0-9_]{0,63}");
  return std::regex_match(name, form) && !reserved_names().count(name);
}

std::string set_number(v1::CaseSpec& c, const std::string& path, double value) {
  const auto steps = parse_steps(path);
  if (steps.empty()) return "not a field path";
  Message* m = &c;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const Step& s = steps[k];
    if (s.name.empty()) return "an index where a field name belongs";
    const FieldDescriptor* f = m->GetDescriptor()->FindFieldByName(s.name);
    if (!f) return "no field '" + s.name + "' in " + m->GetDescriptor()->name();
    const auto* r = m->GetReflection();
    const bool last = k + 1 == steps.size() || (k + 2 == steps.size() && steps[k + 1].name.empty());
    if (f->is_map()) {  // parameters.NAME: the entry of that key
      if (k + 1 >= steps.size()) return "a map, not a number";
      const std::string key = steps[++k].name;
      Message* entry = nullptr;
      for (int i = 0; i < r->FieldSize(*m, f) && !entry; ++i) {
        Message* e = r->MutableRepeatedMessage(m, f, i);
        if (e->GetReflection()->GetString(*e, e->GetDescriptor()->FindFieldByName("key")) == key) entry = e;
      }
      if (!entry) return "no entry '" + key + "' in " + s.name;
      const FieldDescriptor* vf = entry->GetDescriptor()->FindFieldByName("value");
      m = entry->GetReflection()->MutableMessage(entry, vf);
      continue;
    }
    if (f->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
      if (f->is_repeated()) {
        if (k + 1 >= steps.size() || !steps[k + 1].name.empty()) return s.name + " is a list: give an index";
        const long i = steps[++k].index;
        if (i < 0 || i >= r->FieldSize(*m, f))
          return s.name + "[" + std::to_string(i) + "]: the list has " + std::to_string(r->FieldSize(*m, f)) + " items";
        m = r->MutableRepeatedMessage(m, f, int(i));
      } else {
        m = r->MutableMessage(m, f);
      }
      continue;
    }
    if (!last) return s.name + " is a number, with no fields inside";
    const int index = f->is_repeated() ? int(steps.back().index) : -1;
    if (f->is_repeated() && (index < 0 || index >= r->FieldSize(*m, f)))
      return s.name + "[" + std::to_string(index) + "]: no such item";
    const bool whole = std::nearbyint(value) == value;
    switch (f->cpp_type()) {
      case FieldDescriptor::CPPTYPE_DOUBLE:
        f->is_repeated() ? r->SetRepeatedDouble(m, f, index, value) : r->SetDouble(m, f, value);
        return "";
      case FieldDescriptor::CPPTYPE_FLOAT:
        f->is_repeated() ? r->SetRepeatedFloat(m, f, index, float(value)) : r->SetFloat(m, f, float(value));
        return "";
      case FieldDescriptor::CPPTYPE_INT32:
        if (!whole || std::abs(value) > 2147483647.0) return "gives " + number_text(value) + ", not a whole number";
        f->is_repeated() ? r->SetRepeatedInt32(m, f, index, int(value)) : r->SetInt32(m, f, int(value));
        return "";
      case FieldDescriptor::CPPTYPE_INT64:
        if (!whole || std::abs(value) > 9.0e18) return "gives " + number_text(value) + ", not a whole number";
        f->is_repeated() ? r->SetRepeatedInt64(m, f, index, std::int64_t(value)) : r->SetInt64(m, f, std::int64_t(value));
        return "";
      default: return s.name + " is not a number field";
    }
  }
  return "not a number field";
}

void resolve_expressions(v1::CaseSpec& c) {
  if (c.expressions().empty()) return;
  std::vector<FieldError> errors;
  for (const auto& [name, p] : c.parameters())
    if (!valid_parameter_name(name))
      errors.push_back({"parameters." + name, "",
                        "a parameter's name is letters, digits and '_', starting with a letter, and not a function's "
                        "name (sin, sqrt, min, max, ...)"});
  if (!errors.empty()) throw CaseError(std::move(errors));
  // The parameters first: those written as numbers, then the expressions among them as what they
  // use becomes known.
  std::map<std::string, double> known;
  std::map<std::string, std::string> pending;  // name → expression
  for (const auto& [name, p] : c.parameters()) {
    const auto e = c.expressions().find("parameters." + name + ".value");
    if (e == c.expressions().end()) known[name] = p.value();
    else pending[name] = e->second;
  }
  for (bool progress = true; progress && !pending.empty();) {
    progress = false;
    for (auto it = pending.begin(); it != pending.end();) {
      const std::string path = "parameters." + it->first + ".value";
      const Evaluation ev = evaluate(it->second, known);
      if (!ev.unknown.empty() && pending.count(ev.unknown)) {
        ++it;  // waits for another parameter
        continue;
      }
      if (!ev.unknown.empty() || !ev.error.empty() || !std::isfinite(ev.value)) {
        errors.push_back({path, it->second,
                          !ev.unknown.empty() ? unknown_name(ev.unknown, known)
                          : !ev.error.empty() ? ev.error
                                              : "gives " + number_text(ev.value) + ", not a finite number"});
      } else {
        known[it->first] = ev.value;
        (void)set_number(c, path, ev.value);
      }
      it = pending.erase(it);
      progress = true;
    }
  }
  for (const auto& [name, text] : pending)
    errors.push_back({"parameters." + name + ".value", text,
                      "depends on itself through the other parameters (" + [&] {
                        std::string s;
                        for (const auto& [n, t] : pending) s += (s.empty() ? "" : ", ") + n;
                        return s;
                      }() + ")"});
  for (const auto& [path, text] : c.expressions()) {
    if (path.rfind("parameters.", 0) == 0) continue;
    const Evaluation ev = evaluate(text, known);
    if (!ev.unknown.empty()) {
      errors.push_back({path, text, unknown_name(ev.unknown, known)});
      continue;
    }
    if (!ev.error.empty()) {
      errors.push_back({path, text, "not an expression muparser reads: " + ev.error});
      continue;
    }
    if (!std::isfinite(ev.value)) {
      errors.push_back({path, text, "gives " + number_text(ev.value) + ", not a finite number"});
      continue;
    }
    if (const std::string why = set_number(c, path, ev.value); !why.empty()) errors.push_back({path, text, why});
  }
  if (!errors.empty()) throw CaseError(std::move(errors));
}

}  // namespace sph::caselib
