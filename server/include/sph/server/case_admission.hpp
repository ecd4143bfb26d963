#pragma once
// What a case must pass before it is queued: the case-file rules (every bad field named), a
// scene that can be built, and a size this machine can hold. A job that is accepted can run.
#include <cstddef>
#include <stdexcept>
#include <string>

#include "sph/engine/config.hpp"
#include "sph/v1/case.pb.h"

namespace sph::server {

// The case needs more particles than the daemon accepts (RESOURCE_EXHAUSTED).
class CaseTooLarge : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct AdmittedCase {
  SimulationConfig config;
  std::size_t particles = 0;
};

// Throws spec::CaseError (INVALID_ARGUMENT) or CaseTooLarge.
AdmittedCase admit_case(const v1::CaseSpec& spec, long max_particles);

}  // namespace sph::server
