#pragma once
// The CUDA backend's integrators (physics/integration.hpp) and the guard's check of each new
// state. With the lists on they also pack the new state for the next step's passes (PairPacker).
#include "block_max.cuh"
#include "kernels.cuh"

namespace sph::cuda {

// What the guard found in a new state: the first failure code wins (check_state's codes);
// particle is the sorted index.
struct GuardRecord {
  int code;
  int particle;
  double value;
  unsigned int max_move2_bits;  // float bits of the step's largest |Δx|² over every particle (the lists' skin)
};

template <int D>
__device__ __forceinline__ void guard_check(const StateLimits<D>& lim, int i, const double* pos, const float* vel,
                                            float rho, int phase, GuardRecord* rec) {
  double value = 0;
  const int code = check_state<D>(lim, pos, vel, rho, value, phase);
  if (code && atomicCAS(&rec->code, 0, code) == 0) {
    rec->particle = i;
    rec->value = value;
  }
}

// The mutable particle state an integrator kernel reads and writes.
template <int D>
struct IntegratorView {
  double* pos[D];
  float* vel[D];
  float* rho;
  double* pos_old[D];
  float* vel_old[D];
  float* rho_old;
  double* pos_new[D];
  float* vel_new[D];
  float* rho_new;
  const std::uint16_t* body;
  const float* acc[D];
  const float* drho;
  // Shifting scenes: the rates of fluid_pass (null otherwise).
  const float* shift_dr[D];
  const float* shift_dv[D];
  const float* shift_drho;
  int phase1_begin;
  const std::uint8_t* zone;  // open boundaries (open_boundary.hpp); null otherwise
};

template <int D>
__device__ __forceinline__ std::uint8_t zone_at(const IntegratorView<D>& v, int i) {
  return v.zone ? v.zone[i] : std::uint8_t(Zone::kFluid);
}

// Shifting of fluid particle i's new state, when the scene shifts.
template <int D>
__device__ __forceinline__ void shift_state(const IntegratorView<D>& v, int i, double dt, double* p, float* u,
                                            float& rho) {
  if (!v.shift_drho) return;
  float dr[D], dv[D];
  for (int d = 0; d < D; ++d) {
    dr[d] = v.shift_dr[d][i];
    dv[d] = v.shift_dv[d][i];
  }
  apply_shift<D>(dt, dr, dv, v.shift_drho[i], p, u, rho);
}

// Fluid particle i's new state (p before the periodic wrap), into *_new (and packed, as the
// integrators pack); the guard checks it unless the particle is parked. Returns its move squared
// from `from`.
template <class F>
__device__ __forceinline__ float store_fluid_state(const IntegratorView<F::dim>& v, const StateLimits<F::dim>& lim,
                                                   double* const* from, int i, double* p, const float* u, float r,
                                                   bool parked, const PairPacker<F>& pk, GuardRecord* rec) {
  constexpr int D = F::dim;
  float move2 = 0.f;
  for (int d = 0; d < D; ++d) {
    move2 += float((p[d] - from[d][i]) * (p[d] - from[d][i]));
    p[d] = lim.wrap(d, p[d]);
    v.pos_new[d][i] = p[d];
    v.vel_new[d][i] = u[d];
  }
  v.rho_new[i] = r;
  if (pk.on()) pk.pack(i, p, u, r, false);
  if (!parked) guard_check<D>(lim, i, p, u, r, phase_of(i, v.phase1_begin), rec);
  return move2;
}

// Boundary particle i's new state, into *_new: moved from `from` with its body over dt, with
// density r (and packed, as the integrators pack). Returns its move squared.
template <class F>
__device__ __forceinline__ float move_with_body(const IntegratorView<F::dim>& v, const StateLimits<F::dim>& lim,
                                                const PrescribedMotion* motions, double* const* from, int i, double t,
                                                double dt, float r, const PairPacker<F>& pk) {
  constexpr int D = F::dim;
  const std::uint16_t b = v.body[i];
  double p[D];
  float u[D];
  float move2 = 0.f;
  for (int d = 0; d < D; ++d) {
    const double dx = body_displacement(motions, b, t, dt, d);
    move2 += float(dx * dx);
    p[d] = lim.wrap(d, from[d][i] + dx);
    u[d] = float(body_velocity(motions, b, t + dt, d));
    v.pos_new[d][i] = p[d];
    v.vel_new[d][i] = u[d];
  }
  v.rho_new[i] = r;
  if (pk.on()) pk.pack(i, p, u, r, false);
  return move2;
}

// The Verlet step of physics/integration.hpp: the new state goes to *_new (and, with the lists,
// packed for the passes). Every thread reaches the end (no early return), where the step's
// largest move is reduced a block at a time.
template <class F>
__global__ void verlet_update(IntegratorView<F::dim> v, StateLimits<F::dim> lim, const PrescribedMotion* motions,
                              int nb, int n, double t, const StepChoice* choice, bool euler, GuardRecord* rec,
                              PairPacker<F> pk) {
  constexpr int D = F::dim;
  const StepChoice c = *choice;
  if (c.failure != kChoiceOk) return;  // no step: the state stays the last good one
  const VerletStep st = VerletStep::make(c.dt, euler);
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  float move2 = 0.f;
  if (i < n && i >= nb) {
    double p[D];
    float u[D];
    // Open boundaries: a buffer particle moves at its own velocity, a parked one not at all.
    const std::uint8_t z = zone_at(v, i);
    const bool forced = integrates_forces(z), parked = is_parked(z);
    for (int d = 0; d < D; ++d) {
      const float a = forced ? v.acc[d][i] : 0.f;
      p[d] = parked ? v.pos[d][i] : st.position(v.pos[d][i], v.vel[d][i], a);
      u[d] = forced ? st.velocity(v.vel[d][i], v.vel_old[d][i], a) : v.vel[d][i];
    }
    float r = forced ? st.density(v.rho[i], v.rho_old[i], v.drho[i]) : v.rho[i];
    if (forced) shift_state<D>(v, i, st.dt, p, u, r);
    move2 = store_fluid_state<F>(v, lim, v.pos, i, p, u, r, parked, pk, rec);
  } else if (i < n) {
    const float r = boundary_density(st.density(v.rho[i], v.rho_old[i], v.drho[i]), float(lim.rho0));
    move2 = move_with_body<F>(v, lim, motions, v.pos, i, t, st.dt, r, pk);
  }
  block_max_to<1>({{&rec->max_move2_bits}, {move2}});
}

// Symplectic predictor: *_old ← state n; state ← n + ½ (with the lists, packed for the passes).
template <class F>
__global__ void symplectic_predict(IntegratorView<F::dim> v, StateLimits<F::dim> lim, const PrescribedMotion* motions,
                                   int nb, int n, double t, const StepChoice* choice, PairPacker<F> pk) {
  constexpr int D = F::dim;
  const StepChoice c = *choice;
  if (c.failure != kChoiceOk) return;  // no step: the state stays the last good one
  const SymplecticStep st = SymplecticStep::make(c.dt);
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  double p[D];
  float u[D];
  for (int d = 0; d < D; ++d) {
    p[d] = v.pos_old[d][i] = v.pos[d][i];
    u[d] = v.vel_old[d][i] = v.vel[d][i];
  }
  float r = v.rho_old[i] = v.rho[i];
  if (i >= nb) {
    const std::uint8_t z = zone_at(v, i);
    if (is_parked(z)) return;  // it stays where it is, packed as it was
    const bool forced = integrates_forces(z);
    for (int d = 0; d < D; ++d) {
      p[d] = lim.wrap(d, st.predict_position(p[d], u[d]));
      if (forced) u[d] = st.predict(u[d], v.acc[d][i]);
    }
    if (forced) r = st.predict(r, v.drho[i]);
  } else {
    r = boundary_density(st.predict(r, v.drho[i]), float(lim.rho0));
    const std::uint16_t b = v.body[i];
    for (int d = 0; d < D; ++d) {
      p[d] = lim.wrap(d, p[d] + body_displacement(motions, b, t, 0.5 * st.dt, d));
      u[d] = float(body_velocity(motions, b, t + 0.5 * st.dt, d));
    }
  }
  for (int d = 0; d < D; ++d) {
    v.pos[d][i] = p[d];
    v.vel[d][i] = u[d];
  }
  v.rho[i] = r;
  if (pk.on()) pk.pack(i, p, u, r, false);
}

// Symplectic corrector: the new state from *_old and the half-step derivatives, into *_new (and
// packed, as in verlet_update); the step's largest move (from state n) reduced as there.
template <class F>
__global__ void symplectic_correct(IntegratorView<F::dim> v, StateLimits<F::dim> lim, const PrescribedMotion* motions,
                                   int nb, int n, double t, const StepChoice* choice, GuardRecord* rec,
                                   PairPacker<F> pk) {
  constexpr int D = F::dim;
  const StepChoice c = *choice;
  if (c.failure != kChoiceOk) return;
  const SymplecticStep st = SymplecticStep::make(c.dt);
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  float move2 = 0.f;
  if (i < n && i >= nb) {
    double p[D];
    float u[D];
    const std::uint8_t z = zone_at(v, i);
    const bool forced = integrates_forces(z), parked = is_parked(z);
    for (int d = 0; d < D; ++d) {
      u[d] = forced ? st.correct(v.vel_old[d][i], v.acc[d][i]) : v.vel_old[d][i];
      p[d] = parked ? v.pos_old[d][i] : st.correct_position(v.pos_old[d][i], v.vel_old[d][i], u[d]);
    }
    float r = forced ? st.correct(v.rho_old[i], v.drho[i]) : v.rho_old[i];
    if (forced) shift_state<D>(v, i, st.dt, p, u, r);
    move2 = store_fluid_state<F>(v, lim, v.pos_old, i, p, u, r, parked, pk, rec);
  } else if (i < n) {
    const float r = boundary_density(st.correct(v.rho_old[i], v.drho[i]), float(lim.rho0));
    move2 = move_with_body<F>(v, lim, motions, v.pos_old, i, t, st.dt, r, pk);
  }
  block_max_to<1>({{&rec->max_move2_bits}, {move2}});
}

}  // namespace sph::cuda
