#pragma once
#include <string>

namespace sph {
struct RunSummary;
// summary.json: every number a run reports (docs/case-format.md lists the keys).
std::string summary_json(const RunSummary& s);
}  // namespace sph
