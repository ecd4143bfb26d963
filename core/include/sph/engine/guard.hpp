#pragma once
// The stability guard's verdicts, worded once for every backend.
#include <string>

#include "sph/engine/solver.hpp"
#include "sph/physics/time_step.hpp"

namespace sph::guard {

inline GuardFailure non_finite_rate(long particle) {
  return {"non_finite", "non-finite force or density rate", particle, 0, 0};
}
inline GuardFailure non_finite_state(long particle) {
  return {"non_finite", "non-finite position, velocity or density", particle, 0, 0};
}
inline GuardFailure dt_floor(double dt, double floor, DtLimit limit) {
  return {"dt_floor",
          "time step " + std::to_string(dt) + " s fell under the floor " + std::to_string(floor) +
              " s (limit: " + to_string(limit) + ")",
          -1, dt, floor};
}
inline GuardFailure density_error(long particle, double value, double limit) {
  return {"density_error",
          "|rho/rho0 - 1| = " + std::to_string(value) + " exceeds the case's limit " + std::to_string(limit), particle,
          value, limit};
}
inline GuardFailure left_domain(long particle, double coordinate) {
  return {"left_domain", "particle left the domain (coordinate " + std::to_string(coordinate) + " m)", particle,
          coordinate, 0};
}

// Open boundaries: the inlet needs a parked particle of `phase` and the outlet has returned none.
inline GuardFailure particle_budget(int phase, std::size_t spares) {
  return {"particle_budget",
          "the inlet of phase " + std::to_string(phase) + " needs more particles than the outlet has returned (" +
              std::to_string(spares) + " parked at the last sort): raise open_boundaries.spares",
          -1, double(spares), 0};
}

// The rule a run's steps follow (physics/time_step.hpp), from its case. nu_max: 0 unless laminar.
inline DtRule dt_rule(const SimulationConfig& cfg, const ResolvedParams& prm, double nu_max) {
  return {prm.h, prm.c0, cfg.cfl, cfg.dt_fixed, nu_max, prm.dt_capillary, prm.dt_min};
}

inline StepResult step_result(const DtRule& rule, const DtRule::Decision& d) {
  StepResult r;
  r.dt = d.dt;
  r.limit = d.limit;
  if (d.below_floor) r.failure = dt_floor(d.dt, rule.dt_min, d.limit);
  return r;
}

// The step a backend takes from its reductions (DtRule::decide).
inline StepResult step_from_reductions(const SimulationConfig& cfg, const ResolvedParams& prm, double max_force2,
                                       double max_visc, double nu_max, double dt_cap) {
  const DtRule rule = dt_rule(cfg, prm, nu_max);
  return step_result(rule, rule.decide(max_force2, max_visc, dt_cap));
}

}  // namespace sph::guard
