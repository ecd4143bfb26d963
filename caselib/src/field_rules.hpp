// The checks every case field declares on itself in proto/sph/v1/case.proto ((sph.v1.rule):
// its range, and whether its 0 stands for a default), applied by reflection to a whole case, so a
// field added with a rule is checked without a line of C++.
#pragma once

#include <string>
#include <vector>

#include <google/protobuf/message.h>

#include "sph/caselib/case_file.hpp"

namespace sph::caselib {

// Appends one error for each number of `m` (and of every message it holds) outside its declared
// range, its path from `prefix` ("time.cfl", "phases[1].gamma"). A field whose rule names a
// default is not held to the range when it is 0 (proto3's "left out").
void check_field_rules(const google::protobuf::Message& m, const std::string& prefix, std::vector<FieldError>& errors);

// A number as the case's errors show it (ten significant digits).
std::string value_text(double v);

// The rule's range as the error and the docs say it: "in [0.5, 3]", "> 0", "≥ 1", "2 or 3".
std::string range_text(const v1::FieldRule& rule, bool integer);

}  // namespace sph::caselib
