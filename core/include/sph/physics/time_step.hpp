#pragma once
// Time-step limits (docs/physics.md; Monaghan & Kos 1999; Brackbill et al. 1992):
//   Δt_f  = min_a sqrt(h / |f_a|)                                  (force)
//   Δt_cv = min_a h / (c_s + max_b |h v_ab·r_ab / (r² + η²)|)       (sound speed + viscosity)
//   Δt_ν  = 0.125 h² / ν                                           (laminar viscous diffusion)
//   Δt_σ  = 0.25 sqrt(ρ̄ h³ / (2π σ))                              (capillary, with surface tension)
//   Δt    = min(C_CFL · min(Δt_f, Δt_cv), Δt_ν, Δt_σ)
// The limit that gives the minimum is the governing one, reported in every summary.
#include <cmath>
#include <limits>

#include "sph/physics/qualifiers.hpp"

namespace sph {

enum class DtLimit { kForce, kAcoustic, kViscous, kCapillary, kOutputTime, kEndTime, kFixed };

inline const char* to_string(DtLimit l) {
  switch (l) {
    case DtLimit::kForce: return "force";
    case DtLimit::kAcoustic: return "acoustic_viscous";
    case DtLimit::kViscous: return "viscous_diffusion";
    case DtLimit::kCapillary: return "capillary";
    case DtLimit::kOutputTime: return "output_time";
    case DtLimit::kEndTime: return "end_time";
    case DtLimit::kFixed: return "fixed";
  }
  return "?";
}

struct DtChoice {
  double dt;
  DtLimit limit;
};

// max_force2: max_a |f_a|² over fluid; max_visc: max_a max_b |h v_ab·r_ab/(r²+η²)|.
SPH_HD DtChoice choose_dt(double h, double c_s, double cfl, double max_force2, double max_visc, double nu_max) {
  const double inf = std::numeric_limits<double>::infinity();
  const double dt_f = max_force2 > 0 ? sqrt(h / sqrt(max_force2)) : inf;
  const double dt_cv = h / (c_s + max_visc);
  const double dt_nu = nu_max > 0 ? 0.125 * h * h / nu_max : inf;
  DtChoice c{cfl * dt_f, DtLimit::kForce};
  if (cfl * dt_cv < c.dt) c = {cfl * dt_cv, DtLimit::kAcoustic};
  if (dt_nu < c.dt) c = {dt_nu, DtLimit::kViscous};
  return c;
}

// The step a run takes from its reductions: the case's fixed Δt or the governing limit above
// (and the capillary one), flagged under the floor, shortened to land on the next output time.
// Plain numbers, so that a GPU can choose the step where its reductions are.
struct DtRule {
  double h, c0, cfl;
  double dt_fixed;      // > 0: every step takes it
  double nu_max;        // 0 unless laminar
  double dt_capillary;  // 0 without surface tension
  double dt_min;        // the floor

  struct Decision {
    double dt;
    DtLimit limit;
    bool below_floor;  // dt (before the output cap) is under dt_min: the step must not be taken
  };
  SPH_HD Decision decide(double max_force2, double max_visc, double dt_cap) const {
    DtChoice c{dt_fixed, DtLimit::kFixed};
    if (dt_fixed <= 0) {
      c = choose_dt(h, c0, cfl, max_force2, max_visc, nu_max);
      if (dt_capillary > 0 && dt_capillary < c.dt) c = {dt_capillary, DtLimit::kCapillary};
    }
    if (c.dt < dt_min) return {c.dt, c.limit, true};
    if (dt_cap < c.dt) return {dt_cap, DtLimit::kOutputTime, false};
    return {c.dt, c.limit, false};
  }
};

}  // namespace sph
