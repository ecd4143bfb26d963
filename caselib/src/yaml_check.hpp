#pragma once
// A case file's YAML tree checked against the CaseSpec message before protobuf parses it, so that
// every unknown field, bad enum name and wrong kind of value is reported at once, each with its
// line and column (protobuf's JSON parser stops at the first). Unknown names get the nearest
// known one as a suggestion; bad enum names get the list of choices.
#include <yaml-cpp/yaml.h>

#include <google/protobuf/descriptor.h>

#include <map>
#include <string>
#include <vector>

#include "sph/caselib/case_file.hpp"

namespace sph::caselib {

// Checks `node` as a `type`; appends every problem to `errors` and the place of every field it
// visits to `where` (path → line, column). A number field written as text that is not a number
// is an expression (CaseSpec.expressions): it goes to `expressions` (path → text), and the node
// is set to 0 for the JSON conversion that follows; a parameter written as a bare value
// (`U_oil: 0.085`) becomes its `value`. With `expressions` null, such text is an error.
// An enum value may be written by its short name (`wendland_c2`), or, with a warning in
// `warnings`, by its wire name or an older release's; the node is set to the wire name.
void check_yaml(const YAML::Node& node, const google::protobuf::Descriptor* type, const std::string& path,
                std::vector<FieldError>& errors, CaseLocations& where,
                std::map<std::string, std::string>* expressions = nullptr, CaseWarnings* warnings = nullptr);

// The name a case file writes for an enum value: its name without the enum's prefix, in lower
// case (KERNEL_WENDLAND_C2 → wendland_c2, SIDE_X_MIN → x_min).
std::string short_enum_name(const google::protobuf::EnumValueDescriptor* v);

// The value a case file's text names (see check_yaml): the value, whether as this release
// writes it; or null and, in `why`, the choices and the nearest one.
const google::protobuf::EnumValueDescriptor* enum_named(const google::protobuf::EnumDescriptor* e, const std::string& text,
                                                        bool* canonical, std::string* why);

}  // namespace sph::caselib
