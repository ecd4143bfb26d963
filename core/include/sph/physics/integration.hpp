#pragma once
// Per-particle time integration, written once for every backend (each backend's loop calls
// these; see cpu_solver.hpp and cuda/kernels.cuh): the Verlet and Symplectic updates, the
// prescribed motion of boundary bodies, periodic wrapping and the stability guard's test of a
// new particle state.
#include <cmath>
#include <cstdint>

#include "sph/physics/qualifiers.hpp"

namespace sph {

// Verlet (Verlet 1967; Carvalho 2021, §3.4.1, its typo corrected):
//   v^{n+1} = v^{n-1} + 2Δt F^n,  r^{n+1} = r^n + Δt v^n + ½Δt² F^n,  ρ^{n+1} = ρ^{n-1} + 2Δt R^n;
// every N_s-th step (euler) the Euler step v^{n+1} = v^n + Δt F^n, ρ^{n+1} = ρ^n + Δt R^n.
struct VerletStep {
  double dt;
  float dtf, dt2, half_dt2;
  bool euler;

  SPH_HD static VerletStep make(double dt, bool euler) {
    return {dt, float(dt), float(2 * dt), float(0.5 * dt * dt), euler};
  }
  SPH_HD double position(double x, float v, float a) const { return x + dt * v + double(half_dt2 * a); }
  SPH_HD float velocity(float v, float v_old, float a) const { return euler ? v + dtf * a : v_old + dt2 * a; }
  SPH_HD float density(float rho, float rho_old, float drho) const {
    return euler ? rho + dtf * drho : rho_old + dt2 * drho;
  }
};

// Symplectic position-Verlet predictor-corrector (Leimkuhler et al. 1996; Monaghan 2005):
//   r^{n+½} = r^n + ½Δt v^n,  v^{n+½} = v^n + ½Δt F^n,  ρ^{n+½} = ρ^n + ½Δt R^n;
//   v^{n+1} = v^n + Δt F^{n+½},  r^{n+1} = r^n + ½Δt (v^n + v^{n+1}),  ρ^{n+1} = ρ^n + Δt R^{n+½}.
struct SymplecticStep {
  double dt;
  float hdt, dtf;

  SPH_HD static SymplecticStep make(double dt) { return {dt, float(0.5 * dt), float(dt)}; }
  SPH_HD double predict_position(double x, float v) const { return x + double(hdt) * v; }
  SPH_HD float predict(float q, float rate) const { return q + hdt * rate; }
  SPH_HD float correct(float q_old, float rate) const { return q_old + dtf * rate; }
  SPH_HD double correct_position(double x_old, float v_old, float v_new) const {
    return x_old + 0.5 * dt * (double(v_old) + v_new);
  }
};

SPH_HD bool finite(double x) {
#if defined(__CUDA_ARCH__)
  return isfinite(x);
#else
  return std::isfinite(x);
#endif
}

// Dynamic boundary density never falls below ρ0 (as DualSPHysics does), so a wall never pulls fluid.
SPH_HD float boundary_density(float rho, float rho0) { return rho < rho0 ? rho0 : rho; }

// Constant-velocity motion of a boundary body between two times.
struct PrescribedMotion {
  double velocity[3];  // m/s
  double start, stop;  // s
};

// Velocity component d of body `body` at time t; body 0 is fixed, body k ≥ 1 is motions[k-1].
SPH_HD double body_velocity(const PrescribedMotion* motions, std::uint16_t body, double t, int d) {
  if (body == 0) return 0.0;
  const PrescribedMotion& m = motions[body - 1];
  return (t < m.start || t >= m.stop) ? 0.0 : m.velocity[d];
}

// Displacement component d of body `body` over [t, t + dt].
SPH_HD double body_displacement(const PrescribedMotion* motions, std::uint16_t body, double t, double dt, int d) {
  if (body == 0) return 0.0;
  const PrescribedMotion& m = motions[body - 1];
  const double a = t > m.start ? t : m.start;
  const double b = t + dt < m.stop ? t + dt : m.stop;
  return b > a ? m.velocity[d] * (b - a) : 0.0;
}

// The domain box and what the guard allows of a fluid particle's new state.
template <int D>
struct StateLimits {
  double lo[D], hi[D];  // m
  bool periodic[D];
  double rho0;               // kg/m³: the walls' (their density floor)
  double phase_rho0[2];      // kg/m³: each fluid phase's (one fluid: [0])
  double max_density_error;  // |ρ/ρ0 - 1| allowed

  // A position on periodic axis d moved back into [lo, hi).
  SPH_HD double wrap(int d, double x) const {
    if (!periodic[d]) return x;
    const double len = hi[d] - lo[d];
    if (x < lo[d]) return x + len;
    if (x >= hi[d]) return x - len;
    return x;
  }
};

// What the guard found in one particle's new state, by precedence (a lower code wins).
// kGuardBudget is not a state test: the open-boundary pass sets it when the inlet finds no parked
// particle (open_boundary.hpp).
enum GuardCode : int { kGuardOk = 0, kGuardNonFinite = 1, kGuardDensity = 2, kGuardDomain = 3, kGuardBudget = 4 };

// `value` receives |ρ/ρ0 - 1| for a density failure, the offending coordinate for a domain one.
template <int D>
SPH_HD int check_state(const StateLimits<D>& lim, const double* pos, const float* vel, float rho, double& value,
                       int phase = 0) {
  bool ok = finite(rho);
  for (int d = 0; d < D; ++d) ok = ok && finite(pos[d]) && finite(vel[d]);
  if (!ok) return kGuardNonFinite;
  double err = double(rho) / lim.phase_rho0[phase] - 1.0;
  if (err < 0) err = -err;
  if (err > lim.max_density_error) {
    value = err;
    return kGuardDensity;
  }
  int code = kGuardOk;
  for (int d = 0; d < D; ++d)
    if (!lim.periodic[d] && (pos[d] < lim.lo[d] || pos[d] > lim.hi[d])) {
      code = kGuardDomain;
      value = pos[d];
    }
  return code;
}

}  // namespace sph
