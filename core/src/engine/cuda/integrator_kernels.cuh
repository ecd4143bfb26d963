#pragma once
// The CUDA backend's integrator kernels over the per-particle rules of engine/particle_step.hpp,
// with the guard's check of each new state. With the lists on they also pack the new state for
// the next step's passes (PairPacker).
#include "block_max.cuh"
#include "kernels.cuh"
#include "sph/engine/particle_step.hpp"

namespace sph::cuda {

// What the guard found in a new state: the first failure code wins (check_state's codes);
// particle is the sorted index.
struct GuardRecord {
  int code;
  int particle;
  double value;
  unsigned int max_move2_bits;  // float bits of the step's largest |Δx|² over every particle (the lists' skin)
};

// Fluid particle i's guard check (engine/particle_step.hpp's guard_code): the first failure
// found wins the record.
template <int D>
__device__ __forceinline__ void guard_check(const StepView<D>& v, const StateLimits<D>& lim, int i,
                                            const ParticleUpdate<D>& u, int phase, GuardRecord* rec) {
  double value = 0;
  const int code = guard_code<D>(v, lim, i, u, phase, value);
  if (code && atomicCAS(&rec->code, 0, code) == 0) {
    rec->particle = i;
    rec->value = value;
  }
}

// Particle i's update into *_new (and packed, as the integrators pack), fluid ones guarded;
// gives its move squared from `from`.
template <class F>
__device__ __forceinline__ float store_update(const StepView<F::dim>& v, const StateLimits<F::dim>& lim,
                                              double* const* from, int i, int nb, int phase1_begin,
                                              ParticleUpdate<F::dim>& u, const PairPacker<F>& pk, GuardRecord* rec) {
  const float move2 = write_update<F::dim>(lim, v.pos_new, v.vel_new, v.rho_new, i, u, from);
  if (pk.on()) pk.pack(i, u.pos, u.vel, u.rho, false);
  if (i >= nb) guard_check<F::dim>(v, lim, i, u, phase_of(i, phase1_begin), rec);
  return move2;
}

// The Verlet step: the new state goes to *_new (and, with the lists, packed for the passes).
// Every thread reaches the end (no early return), where the step's largest move is reduced a
// block at a time.
template <class F>
__global__ void verlet_update_kernel(StepView<F::dim> v, StateLimits<F::dim> lim, const PrescribedMotion* motions, int nb,
                              int n, int phase1_begin, double t, const StepChoice* choice, bool euler,
                              GuardRecord* rec, PairPacker<F> pk) {
  constexpr int D = F::dim;
  const StepChoice c = *choice;
  if (c.failure != kChoiceOk) return;  // no step: the state stays the last good one
  const VerletStep st = VerletStep::make(c.dt, euler);
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  float move2 = 0.f;
  if (i < n) {
    ParticleUpdate<D> u =
        i >= nb ? verlet_fluid<D>(v, i, st) : verlet_wall<D>(v, i, st, motions, t, float(lim.rho0));
    move2 = store_update<F>(v, lim, v.pos, i, nb, phase1_begin, u, pk, rec);
  }
  block_max_to<1>({{&rec->max_move2_bits}, {move2}});
}

// Symplectic predictor: *_old ← state n; state ← n + ½ (with the lists, packed for the passes).
template <class F>
__global__ void symplectic_predict_kernel(StepView<F::dim> v, StateLimits<F::dim> lim, const PrescribedMotion* motions,
                                   int nb, int n, double t, const StepChoice* choice, PairPacker<F> pk) {
  constexpr int D = F::dim;
  const StepChoice c = *choice;
  if (c.failure != kChoiceOk) return;  // no step: the state stays the last good one
  const SymplecticStep st = SymplecticStep::make(c.dt);
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  keep_start_of_step<D>(v, i);
  if (i >= nb && is_parked(v.zone_of(i))) return;  // it stays where it is, packed as it was
  ParticleUpdate<D> u = i >= nb ? symplectic_predict_fluid<D>(v, i, st)
                                : symplectic_predict_wall<D>(v, i, st, motions, t, float(lim.rho0));
  write_update<D>(lim, v.pos, v.vel, v.rho, i, u, v.pos_old);
  if (pk.on()) pk.pack(i, u.pos, u.vel, u.rho, false);
}

// Symplectic corrector: the new state from *_old and the half-step derivatives, into *_new (and
// packed, as in verlet_update_kernel); the step's largest move (from state n) reduced as there.
template <class F>
__global__ void symplectic_correct_kernel(StepView<F::dim> v, StateLimits<F::dim> lim, const PrescribedMotion* motions,
                                   int nb, int n, int phase1_begin, double t, const StepChoice* choice,
                                   GuardRecord* rec, PairPacker<F> pk) {
  constexpr int D = F::dim;
  const StepChoice c = *choice;
  if (c.failure != kChoiceOk) return;
  const SymplecticStep st = SymplecticStep::make(c.dt);
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  float move2 = 0.f;
  if (i < n) {
    ParticleUpdate<D> u = i >= nb ? symplectic_correct_fluid<D>(v, i, st)
                                  : symplectic_correct_wall<D>(v, i, st, motions, t, float(lim.rho0));
    move2 = store_update<F>(v, lim, v.pos_old, i, nb, phase1_begin, u, pk, rec);
  }
  block_max_to<1>({{&rec->max_move2_bits}, {move2}});
}

}  // namespace sph::cuda
