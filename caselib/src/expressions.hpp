#pragma once
// Parameters and expressions of a case (CaseSpec.parameters, CaseSpec.expressions): each
// expression is evaluated by muparser (Debian's libmuparser) with the parameters as its
// variables, and its value written into the field at its path. Parameters may be expressions of
// other parameters ("parameters.U_mix.value": "(U_oil + U_water) / 2"), worked out first, in
// the order they depend on each other.
#include <string>
#include <vector>

#include "sph/caselib/case_file.hpp"

namespace sph::caselib {

// Evaluates every expression of `c` and sets its field. Throws CaseError with every failure at
// once, each naming the field, the expression, and the unknown name or the bad value.
void resolve_expressions(v1::CaseSpec& c);

// Writes `value` into the number field at `path` ("walls[3].box.min.x", "parameters.U.value").
// Returns "" or why it cannot: no such field, not a number field, an index past the end, a
// fractional value for a whole-number field.
std::string set_number(v1::CaseSpec& c, const std::string& path, double value);

// A parameter's name: letters, digits and '_', starting with a letter; not one of muparser's
// functions or constants (sin, max, _pi, ...).
bool valid_parameter_name(const std::string& name);

}  // namespace sph::caselib
