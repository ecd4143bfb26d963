#include "field_rules.hpp"

#include <cmath>
#include <sstream>

#include "sph/v1/field_rule.pb.h"

namespace sph::caselib {
namespace {

using google::protobuf::FieldDescriptor;

bool in_range(const v1::FieldRule& r, double v) {
  if (r.has_min() && (r.min_exclusive() ? !(v > r.min()) : !(v >= r.min()))) return false;
  if (r.has_max() && (r.max_exclusive() ? !(v < r.max()) : !(v <= r.max()))) return false;
  return true;
}

double number(const google::protobuf::Message& m, const FieldDescriptor* f, int i) {
  const auto* refl = m.GetReflection();
  const bool rep = f->is_repeated();
  switch (f->cpp_type()) {
    case FieldDescriptor::CPPTYPE_DOUBLE: return rep ? refl->GetRepeatedDouble(m, f, i) : refl->GetDouble(m, f);
    case FieldDescriptor::CPPTYPE_FLOAT: return rep ? refl->GetRepeatedFloat(m, f, i) : refl->GetFloat(m, f);
    case FieldDescriptor::CPPTYPE_INT32: return rep ? refl->GetRepeatedInt32(m, f, i) : refl->GetInt32(m, f);
    case FieldDescriptor::CPPTYPE_INT64: return double(rep ? refl->GetRepeatedInt64(m, f, i) : refl->GetInt64(m, f));
    case FieldDescriptor::CPPTYPE_UINT32: return rep ? refl->GetRepeatedUInt32(m, f, i) : refl->GetUInt32(m, f);
    case FieldDescriptor::CPPTYPE_UINT64: return double(rep ? refl->GetRepeatedUInt64(m, f, i) : refl->GetUInt64(m, f));
    default: return 0;
  }
}

bool is_integer(const FieldDescriptor* f) {
  const auto t = f->cpp_type();
  return t == FieldDescriptor::CPPTYPE_INT32 || t == FieldDescriptor::CPPTYPE_INT64 ||
         t == FieldDescriptor::CPPTYPE_UINT32 || t == FieldDescriptor::CPPTYPE_UINT64;
}

}  // namespace

std::string value_text(double v) {
  std::ostringstream o;
  o.precision(10);
  o << v;
  return o.str();
}

std::string range_text(const v1::FieldRule& r, bool integer) {
  if (r.has_min() && r.has_max()) {
    if (integer && !r.min_exclusive() && !r.max_exclusive() && r.max() - r.min() == 1)
      return value_text(r.min()) + " or " + value_text(r.max());
    return "in " + std::string(r.min_exclusive() ? "(" : "[") + value_text(r.min()) + ", " + value_text(r.max()) +
           (r.max_exclusive() ? ")" : "]");
  }
  if (r.has_min()) return (r.min_exclusive() ? "> " : "≥ ") + value_text(r.min());
  if (r.has_max()) return (r.max_exclusive() ? "< " : "≤ ") + value_text(r.max());
  return "";
}

void check_field_rules(const google::protobuf::Message& m, const std::string& prefix, std::vector<FieldError>& errors) {
  const auto* desc = m.GetDescriptor();
  const auto* refl = m.GetReflection();
  // Every field, set or not: proto3 does not list a number left at 0, and a required one's 0 is
  // what the range refuses.
  for (int k = 0; k < desc->field_count(); ++k) {
    const FieldDescriptor* f = desc->field(k);
    const std::string path = prefix.empty() ? f->name() : prefix + "." + f->name();
    const int n = f->is_repeated() ? refl->FieldSize(m, f) : 1;
    if (f->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
      for (int i = 0; i < n; ++i) {
        if (f->is_repeated()) {
          check_field_rules(refl->GetRepeatedMessage(m, f, i), path + "[" + std::to_string(i) + "]", errors);
        } else if (refl->HasField(m, f)) {  // a message left out has nothing to check
          check_field_rules(refl->GetMessage(m, f), path, errors);
        }
      }
      continue;
    }
    const auto item = [&](int i) { return f->is_repeated() ? path + "[" + std::to_string(i) + "]" : path; };
    if (!f->options().HasExtension(v1::rule)) continue;
    const v1::FieldRule& rule = f->options().GetExtension(v1::rule);
    if (!rule.has_min() && !rule.has_max()) continue;
    if (f->cpp_type() == FieldDescriptor::CPPTYPE_STRING || f->cpp_type() == FieldDescriptor::CPPTYPE_BOOL ||
        f->cpp_type() == FieldDescriptor::CPPTYPE_ENUM)
      continue;
    // A field with a default is optional (explicit presence): left out, the default stands;
    // written, its value is judged, 0 included.
    if (!f->is_repeated() && f->has_presence() && !refl->HasField(m, f)) continue;
    for (int i = 0; i < n; ++i) {
      const double v = number(m, f, i);
      if (!in_range(rule, v))
        errors.push_back({item(i),
                          is_integer(f) ? std::to_string(static_cast<long long>(v)) : value_text(v),
                          "must be " + range_text(rule, is_integer(f)) +
                              (rule.default_value().empty() ? "" : " (leave it out for the default, " + rule.default_value() + ")")});
    }
  }
}

}  // namespace sph::caselib
