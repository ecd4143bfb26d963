#pragma once
// What a field path of a case means to a reader, with its unit: the axis title of a sweep's
// plot ("water velocity (m/s)" for fluid_blocks[0].velocity.x where block 0 holds water),
// not the path itself.
#include <string>

#include "sph/v1/case.pb.h"

namespace sph::caselib {

// A label for `path` (as an override names it) in case `c`; the path itself with a unit when
// no better name is known, and the bare path when not even a unit is.
std::string field_label(const v1::CaseSpec& c, const std::string& path);

}  // namespace sph::caselib
