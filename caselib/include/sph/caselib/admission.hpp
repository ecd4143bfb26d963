#pragma once
// What a case must pass before it runs, the same wherever it is judged (sphd before it queues a
// case, `sphctl validate`, `sphctl run --local`, the dashboard's Check through sphd): the
// case-file rules (every bad field named), the physics rules that join fields (sound speed
// against the feeds, pistons clear of walls, an outlet with something feeding it), a size the
// machine can hold (particles and neighbour cells, estimated before anything is built), a number
// of steps that can finish, and a scene that can be built. A case that is admitted can run.
#include <cstddef>
#include <stdexcept>
#include <string>

#include "sph/model/config.hpp"
#include "sph/v1/case.pb.h"

namespace sph::caselib {

// The case needs more of the machine than the daemon accepts (RESOURCE_EXHAUSTED).
class CaseTooLarge : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A daemon's limits (its settings); the defaults are sphd's, and what `sphctl validate` judges by.
struct AdmissionLimits {
  long max_particles = 10'000'000;
  // Neighbour cells of the domain: each costs a few bytes on the host and the GPU whether or not
  // a particle is in it, so a 1e7 m domain around a small scene is refused here.
  double max_cells = 2e8;
  // end_time over the largest step the case can take (its fixed step, else the acoustic limit
  // C_CFL h / c0): a case that needs more steps than this cannot finish.
  double max_steps = 1e9;
};

struct AdmittedCase {
  v1::CaseSpec spec;  // as admitted: every expression worked out (what a job stores and runs)
  SimulationConfig config;
  std::size_t particles = 0;
};

// Throws CaseError (INVALID_ARGUMENT: each error names its field) or CaseTooLarge; never
// another exception for a case's values, however large or small.
AdmittedCase admit_case(const v1::CaseSpec& spec, const AdmissionLimits& limits);

// No limits on size or steps: the physics rules and the scene alone (a run on one's own machine).
AdmissionLimits unlimited();

}  // namespace sph::caselib
