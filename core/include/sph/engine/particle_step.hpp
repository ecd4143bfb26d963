#pragma once
// The step's per-particle rules, written once for every backend's loop (the OpenMP loops of
// core/src/engine/cpu/cpu_solver.hpp, the kernels of core/src/engine/cuda/integrator_kernels.cuh):
// what the forces move (open boundaries: a buffer particle keeps its velocity, a parked one stays
// where it is), the Verlet and Symplectic updates of a fluid particle with its shifting, a wall
// particle carried by its body, and the open-boundary zone change after a step. The integrators'
// formulas are physics/integration.hpp's; a backend owns only the loop, the storage, the sort and
// how it reduces (the guard's first failure, the lists' largest move).
#include <cstdint>

#include "sph/physics/integration.hpp"
#include "sph/physics/open_boundary.hpp"
#include "sph/physics/shifting.hpp"

namespace sph {

// The particle state an integrator reads and writes, one array per axis and field (the CPU's
// vectors or the device's arrays, the same structure-of-arrays layout), indexed by sorted index.
template <int D>
struct StepView {
  double* pos[D];
  float* vel[D];
  float* rho;
  double* pos_old[D];  // Symplectic: the state at the start of the step (null under Verlet)
  float* vel_old[D];   // Verlet: n - 1; Symplectic: the start of the step
  float* rho_old;
  double* pos_new[D];  // the step's result, swapped in once the guard passes it
  float* vel_new[D];
  float* rho_new;
  const std::uint16_t* body;
  const float* acc[D];  // the rates of the last force evaluation
  const float* drho;
  // Shifting scenes: δr/Δt and the corrections of v and ρ per unit Δt (null otherwise).
  const float* shift_dr[D];
  const float* shift_dv[D];
  const float* shift_drho;
  const std::uint8_t* zone;  // open boundaries (open_boundary.hpp); null otherwise

  SPH_HD std::uint8_t zone_of(int i) const { return zone ? zone[i] : std::uint8_t(Zone::kFluid); }
};

// One particle's new state, before the periodic wrap.
template <int D>
struct ParticleUpdate {
  double pos[D];
  float vel[D];
  float rho;
};

// Particle shifting (shifting.hpp) of fluid particle i's new state, where the scene shifts.
template <int D>
SPH_HD void shift_update(const StepView<D>& v, int i, double dt, ParticleUpdate<D>& u) {
  if (!v.shift_drho) return;
  float dr[D], dv[D];
  for (int d = 0; d < D; ++d) {
    dr[d] = v.shift_dr[d][i];
    dv[d] = v.shift_dv[d][i];
  }
  apply_shift<D>(dt, dr, dv, v.shift_drho[i], u.pos, u.vel, u.rho);
}

// Verlet, fluid particle i (integration.hpp's VerletStep).
template <int D>
SPH_HD ParticleUpdate<D> verlet_fluid(const StepView<D>& v, int i, const VerletStep& st) {
  const std::uint8_t z = v.zone_of(i);
  const bool forced = integrates_forces(z), parked = is_parked(z);
  ParticleUpdate<D> u;
  for (int d = 0; d < D; ++d) {
    const float a = forced ? v.acc[d][i] : 0.f;
    u.pos[d] = parked ? v.pos[d][i] : st.position(v.pos[d][i], v.vel[d][i], a);
    u.vel[d] = forced ? st.velocity(v.vel[d][i], v.vel_old[d][i], a) : v.vel[d][i];
  }
  u.rho = forced ? st.density(v.rho[i], v.rho_old[i], v.drho[i]) : v.rho[i];
  if (forced) shift_update<D>(v, i, st.dt, u);
  return u;
}

// Wall particle i carried by its body from `from` over [t, t + dt], with density rho (never
// under the walls' ρ0: boundary_density).
template <int D>
SPH_HD ParticleUpdate<D> wall_update(const StepView<D>& v, int i, double* const* from, const PrescribedMotion* motions,
                                     double t, double dt, float rho, float rho0) {
  ParticleUpdate<D> u;
  const std::uint16_t b = v.body[i];
  for (int d = 0; d < D; ++d) {
    u.pos[d] = from[d][i] + body_displacement(motions, b, t, dt, d);
    u.vel[d] = float(body_velocity(motions, b, t + dt, d));
  }
  u.rho = boundary_density(rho, rho0);
  return u;
}

template <int D>
SPH_HD ParticleUpdate<D> verlet_wall(const StepView<D>& v, int i, const VerletStep& st,
                                     const PrescribedMotion* motions, double t, float rho0) {
  return wall_update<D>(v, i, v.pos, motions, t, st.dt, st.density(v.rho[i], v.rho_old[i], v.drho[i]), rho0);
}

// Symplectic predictor, fluid particle i: the state at n + ½ (a parked particle's is its own).
template <int D>
SPH_HD ParticleUpdate<D> symplectic_predict_fluid(const StepView<D>& v, int i, const SymplecticStep& st) {
  const std::uint8_t z = v.zone_of(i);
  const bool forced = integrates_forces(z), parked = is_parked(z);
  ParticleUpdate<D> u;
  for (int d = 0; d < D; ++d) {
    u.pos[d] = parked ? v.pos[d][i] : st.predict_position(v.pos[d][i], v.vel[d][i]);
    u.vel[d] = forced ? st.predict(v.vel[d][i], v.acc[d][i]) : v.vel[d][i];
  }
  u.rho = forced ? st.predict(v.rho[i], v.drho[i]) : v.rho[i];
  return u;
}

template <int D>
SPH_HD ParticleUpdate<D> symplectic_predict_wall(const StepView<D>& v, int i, const SymplecticStep& st,
                                                 const PrescribedMotion* motions, double t, float rho0) {
  return wall_update<D>(v, i, v.pos, motions, t, 0.5 * st.dt, st.predict(v.rho[i], v.drho[i]), rho0);
}

// Symplectic corrector, fluid particle i: the state at n + 1 from the start of the step and the
// rates at n + ½.
template <int D>
SPH_HD ParticleUpdate<D> symplectic_correct_fluid(const StepView<D>& v, int i, const SymplecticStep& st) {
  const std::uint8_t z = v.zone_of(i);
  const bool forced = integrates_forces(z), parked = is_parked(z);
  ParticleUpdate<D> u;
  for (int d = 0; d < D; ++d) {
    u.vel[d] = forced ? st.correct(v.vel_old[d][i], v.acc[d][i]) : v.vel_old[d][i];
    u.pos[d] = parked ? v.pos_old[d][i] : st.correct_position(v.pos_old[d][i], v.vel_old[d][i], u.vel[d]);
  }
  u.rho = forced ? st.correct(v.rho_old[i], v.drho[i]) : v.rho_old[i];
  if (forced) shift_update<D>(v, i, st.dt, u);
  return u;
}

template <int D>
SPH_HD ParticleUpdate<D> symplectic_correct_wall(const StepView<D>& v, int i, const SymplecticStep& st,
                                                 const PrescribedMotion* motions, double t, float rho0) {
  return wall_update<D>(v, i, v.pos_old, motions, t, st.dt, st.correct(v.rho_old[i], v.drho[i]), rho0);
}

// The symplectic predictor's copy of particle i's state at the start of the step into *_old.
template <int D>
SPH_HD void keep_start_of_step(const StepView<D>& v, int i) {
  for (int d = 0; d < D; ++d) {
    v.pos_old[d][i] = v.pos[d][i];
    v.vel_old[d][i] = v.vel[d][i];
  }
  v.rho_old[i] = v.rho[i];
}

// Writes update u of particle i, wrapped on the periodic axes, into (pos, vel, rho); gives its
// move squared from `from` (before the wrap), which the lists' skin bounds.
template <int D>
SPH_HD float write_update(const StateLimits<D>& lim, double* const* pos, float* const* vel, float* rho, int i,
                          ParticleUpdate<D>& u, double* const* from) {
  float move2 = 0.f;
  for (int d = 0; d < D; ++d) {
    const double dx = u.pos[d] - from[d][i];
    move2 += float(dx * dx);
    u.pos[d] = lim.wrap(d, u.pos[d]);
    pos[d][i] = u.pos[d];
    vel[d][i] = u.vel[d];
  }
  rho[i] = u.rho;
  return move2;
}

// The guard's code for fluid particle i's written update (check_state; a parked particle is not
// checked: it is out of the flow).
template <int D>
SPH_HD int guard_code(const StepView<D>& v, const StateLimits<D>& lim, int i, const ParticleUpdate<D>& u, int phase,
                      double& value) {
  if (is_parked(v.zone_of(i))) return kGuardOk;
  return check_state<D>(lim, u.pos, u.vel, u.rho, value, phase);
}

// After a step, an active fluid particle's zone change (open_boundary.hpp): its new zone, an
// inlet particle's velocity times the step's gain of its phase's fluctuation; true where it has
// just entered the domain, so that the inlet needs a new particle behind it.
SPH_HD bool change_zone(const OpenBoundaryPlanes& planes, std::uint8_t& zone, double x, float& vel_x, float gain) {
  const ZoneChange c = zone_after_step(planes, Zone(zone), x);
  zone = std::uint8_t(c.zone);
  if (c.zone == Zone::kInlet) vel_x *= gain;
  return c.spawn;
}

}  // namespace sph
