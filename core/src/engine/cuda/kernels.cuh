#pragma once
// The CUDA backend's kernels. Like the OpenMP loops, they own iteration and memory only: every
// formula comes from core/include/sph/physics/. The grid, the state view and the species-major
// order are in cells.cuh; the neighbour lists the passes walk in neighbour_lists.cuh.
#include "cells.cuh"
#include "neighbour_lists.cuh"
#include "sph/physics/time_step.hpp"

namespace sph::cuda {

template <int D>
struct DerivView {
  float* acc[D];
  float* drho;
  float* visc_max;
  float* wall_vel[D];  // laminar only
  float* shift_dr[D];  // shifting only: δr/Δt and the corrections per unit Δt
  float* shift_dv[D];
  float* shift_drho;
  SymTensor<D>* tension;  // surface tension only: Π of each particle
  SymTensor<D>* tau;      // SPS only: τ of each particle
};


// `zone`: null unless the run has open boundaries.
template <int D>
__global__ void compute_keys(DeviceGrid<D> g, StateView<D> s, const std::uint8_t* kind, const std::uint8_t* zone,
                             int n, std::uint32_t* keys, std::uint32_t* idx) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  int c[D];
  for (int d = 0; d < D; ++d) c[d] = g.coord(d, s.pos[d][i]);
  const bool parked = zone && is_parked(zone[i]);
  keys[i] = std::uint32_t(kind[i]) * std::uint32_t(g.stride) + std::uint32_t(parked ? g.cells : g.linear(c));
  idx[i] = std::uint32_t(i);
}

template <class T>
__global__ void gather(const std::uint32_t* perm, const T* src, T* dst, int n) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) dst[i] = src[perm[i]];
}

// begin[k] = first sorted index with key ≥ k, for every k in [0, nkeys]: one thread per key, a
// binary search over the sorted keys. (Filling the gaps between consecutive keys from the
// particles' side left one thread walking every empty cell of a mostly empty domain: 26 ms a
// step at 1.3M particles.)
__global__ inline void cell_begin(const std::uint32_t* keys, int n, std::uint32_t nkeys, std::uint32_t* begin) {
  const std::uint32_t k = blockIdx.x * blockDim.x + threadIdx.x;
  if (k > nkeys) return;
  int lo = 0, hi = n;
  while (lo < hi) {
    const int mid = (lo + hi) >> 1;
    if (keys[mid] < k) lo = mid + 1;
    else hi = mid;
  }
  begin[k] = std::uint32_t(lo);
}

template <int D>
struct OffsetView {
  const double* pos[D];
  const float* vel[D];
  const float* rho;
  int* cell[D];
  float4* near;
  float4* state;
};

// Cell-relative offsets (see cell_list.hpp) and pressure from the EOS of the particle's phase,
// packed as the pairs read them. `assign_cells`: each particle takes the cell it is in (after a
// sort); otherwise it keeps the cell of the last sort, which its neighbour list refers to, and
// its offset may run up to skin/2 past that cell (on a periodic axis, the nearest image of it).
template <class F>
__global__ void offsets_and_pressure(DeviceGrid<F::dim> g, OffsetView<F::dim> v, TaitEos eos, PairParams<F> prm,
                                     int nb, int phase1_begin, int n, bool assign_cells) {
  constexpr int D = F::dim;
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  float o[3] = {0.f, 0.f, 0.f}, u[3] = {0.f, 0.f, 0.f};
  for (int d = 0; d < D; ++d) {
    const double x = v.pos[d][i];
    int c;
    if (assign_cells) {
      c = g.coord(d, x);
      v.cell[d][i] = c;
    } else {
      c = v.cell[d][i];
    }
    double off = x - (g.origin[d] + c * g.cell_size[d]);
    if (!assign_cells && g.periodic[d]) {
      const double period = g.n[d] * g.cell_size[d];
      off -= period * rint(off / period);
    }
    o[d] = float(off);
    u[d] = v.vel[d][i];
  }
  const float rho = v.rho[i];
  float p;
  if constexpr (F::multiphase) {
    p = i < nb ? prm.phases.wall_pressure(rho) : prm.phases.pressure(rho, phase_of(i, phase1_begin));
  } else {
    p = eos.pressure(rho);
  }
  v.near[i] = make_float4(o[0], o[1], o[2], p);
  v.state[i] = make_float4(u[0], u[1], u[2], rho);
}


// Boundary particles [0, nb): continuity from fluid neighbours and (laminar) no-slip velocity.
template <class F>
__global__ void boundary_pass(DeviceGrid<F::dim> g, StateView<F::dim> s, NeighbourListView list, PairParams<F> prm,
                              int nb, float support2, DerivView<F::dim> out) {
  constexpr int D = F::dim;
  const int a = blockIdx.x * blockDim.x + threadIdx.x;
  if (a >= nb) return;
  int c[D];
  Vec<D> va;
  for (int d = 0; d < D; ++d) {
    c[d] = s.cell[d][a];
    va[d] = s.vel[d][a];
  }
  const Vec<D> oa = first_components<D>(s.near[a]);
  const float rho_a = s.rho[a];
  float drho = 0.f;
  NoSlipAccumulator<D> ns;
  for_each_candidate<F>(g, s, list, a, c, nb, 1, [&](int b, const float* shift, int species) {
    Vec<D> r;
    const float r2 = separation<D>(oa, shift, __ldg(&s.near[b]), r);
    if (r2 >= support2) return;
    const float4 st = __ldg(&s.state[b]);
    const Vec<D> vb = first_components<D>(st);
    drho += gather_boundary_pair<F>(prm, r, r2, va - vb, rho_a, st.w, species - 1);
    if constexpr (F::laminar) no_slip_pair<F>(prm, r2, vb, ns);
  });
  for (int d = 0; d < D; ++d) out.acc[d][a] = 0.f;
  out.drho[a] = drho;
  out.visc_max[a] = 0.f;
  if constexpr (F::laminar) {
    const Vec<D> vw = no_slip_velocity(va, ns);
    for (int d = 0; d < D; ++d) out.wall_vel[d][a] = vw[d];
  }
}

// Particle i's pre-pass results, as far as the scene computes them.
template <class F>
__device__ __forceinline__ PrepassResult<F::dim> prepass_of(const DerivView<F::dim>& out, int i) {
  PrepassResult<F::dim> r;
  if constexpr (F::surface_tension) r.tension = out.tension[i];
  if constexpr (F::sps) r.tau = out.tau[i];
  return r;
}

// The pre-pass of fluid particles [nb, n): Π (surface tension) and τ (SPS). Surface tension
// alone needs only the other phase's neighbours; SPS needs every fluid neighbour.
template <class F>
__global__ void prepass(DeviceGrid<F::dim> g, StateView<F::dim> s, PairParams<F> prm, int nb, int n, float support2,
                        DerivView<F::dim> out) {
  constexpr int D = F::dim;
  const int a = nb + blockIdx.x * blockDim.x + threadIdx.x;
  if (a >= n) return;
  if (s.zone && is_parked(s.zone[a])) return;
  int c[D];
  ParticleState<D> sa;
  for (int d = 0; d < D; ++d) {
    c[d] = s.cell[d][a];
    sa.vel[d] = s.vel[d][a];
  }
  const Vec<D> oa = first_components<D>(s.near[a]);
  sa.rho = s.rho[a];
  if constexpr (F::multiphase) sa.phase = phase_of(a, s.phase1_begin);
  PrepassAccumulator<D> acc;
  for_each_neighbour_cell<D>(g, c, [&](int lin, const float* shift) {
    for (int species = 1; species < kSpecies<F>; ++species) {
      if constexpr (!F::sps) {
        if (species - 1 == sa.phase) continue;  // same-phase pairs add nothing to ∇C
      }
      const std::uint32_t key = std::uint32_t(species) * std::uint32_t(g.stride) + std::uint32_t(lin);
      const std::uint32_t b0 = s.begin[key], b1 = s.begin[key + 1];
      for (std::uint32_t b = b0; b < b1; ++b) {
        Vec<D> r;
        const float r2 = separation<D>(oa, shift, __ldg(&s.near[b]), r);
        if (r2 >= support2 || int(b) == a) continue;
        const float4 st = __ldg(&s.state[b]);
        ParticleState<D> sb;
        sb.vel = first_components<D>(st);
        sb.rho = st.w;
        sb.phase = species - 1;
        gather_prepass_pair<F>(prm, r, r2, sa, sb, acc);
      }
    }
  });
  const PrepassResult<D> res = finish_prepass<F>(prm, acc, sa.rho);
  if constexpr (F::surface_tension) out.tension[a] = res.tension;
  if constexpr (F::sps) out.tau[a] = res.tau;
}

// Blocks of the plain fluid pass an SM holds at once (a tuning knob, measured by variant builds;
// 1: no bound). Unbounded it takes 48-53 registers, 5 blocks of 256 an SM; 6 caps it at 40 (75 %
// occupancy, no spills), which ran the 2D dam break at 1.3M particles 2.9 % and the 3D one at
// 1.2M 5.3 % faster on an H100 (docs/performance.md). Passes with more terms keep their registers.
#ifndef SPH_CUDA_FLUID_MIN_BLOCKS
#define SPH_CUDA_FLUID_MIN_BLOCKS 6
#endif
template <class F>
constexpr int fluid_min_blocks() {
  return F::multiphase || F::shifting || F::prepass || F::laminar ? 1 : SPH_CUDA_FLUID_MIN_BLOCKS;
}

// Fluid particles [nb, n): momentum and continuity from every neighbour (and the terms the
// scene's features add).
template <class F>
__global__ void __launch_bounds__(kBlock, fluid_min_blocks<F>())
    fluid_pass(DeviceGrid<F::dim> g, StateView<F::dim> s, NeighbourListView list, PairParams<F> prm,
               Vec<F::dim> gravity, int nb, int n, float support2, DerivView<F::dim> out) {
  constexpr int D = F::dim;
  const int a = nb + blockIdx.x * blockDim.x + threadIdx.x;
  if (a >= n) return;
  if (s.zone && is_parked(s.zone[a])) return;  // its rates are never read (reduce_step, integrators)
  int c[D];
  ParticleState<D> sa;
  for (int d = 0; d < D; ++d) {
    c[d] = s.cell[d][a];
    sa.vel[d] = s.vel[d][a];
  }
  const float4 own = s.near[a];
  const Vec<D> oa = first_components<D>(own);
  sa.pressure = own.w;
  sa.rho = s.rho[a];
  if constexpr (F::multiphase) sa.phase = phase_of(a, s.phase1_begin);
  const PrepassResult<D> pre_a = prepass_of<F>(out, a);
  FluidGather<F> acc;
  for_each_candidate<F>(g, s, list, a, c, nb, 0, [&](int b, const float* shift, int species) {
    const float4 nb4 = __ldg(&s.near[b]);
    Neighbour<D> nbr;
    nbr.r2 = separation<D>(oa, shift, nb4, nbr.r);
    if (nbr.r2 >= support2 || b == a) return;
    const bool b_fluid = species > 0;
    const float4 st = __ldg(&s.state[b]);
    nbr.s.vel = first_components<D>(st);
    nbr.s.rho = st.w;
    nbr.s.pressure = nb4.w;
    nbr.s.phase = b_fluid ? species - 1 : 0;
    nbr.fluid = b_fluid;
    // Laminar scenes: a wall neighbour shows the viscous term its no-slip velocity.
    Vec<D> vw;
    if constexpr (F::laminar) {
      if (!b_fluid) {
        for (int d = 0; d < D; ++d) vw[d] = out.wall_vel[d][b];
        nbr.visc_vel = &vw;
      }
    }
    gather_fluid_pair<F>(prm, sa, nbr, acc);
    if constexpr (F::prepass) {
      if (b_fluid) gather_prepass_terms<F>(prm, sa, nbr, pre_a, prepass_of<F>(out, b), acc);
    }
  });
  for (int d = 0; d < D; ++d) out.acc[d][a] = acc.base.acc[d] + gravity[d];
  out.drho[a] = acc.base.drho;
  out.visc_max[a] = acc.base.visc_max;
  if constexpr (F::shifting) {
    const ShiftRate<D> sr = shift_rate<D>(prm.shifting, acc.shift, sa.vel);
    for (int d = 0; d < D; ++d) {
      out.shift_dr[d][a] = sr.dr[d];
      out.shift_dv[d][a] = sr.dv[d];
    }
    out.shift_drho[a] = sr.drho;
  }
}

// Reductions for Δt and the guard: max |f|², max visc over fluid; any non-finite derivative;
// and max |v|² over every particle, which bounds how far the Symplectic predictor moves them
// (the neighbour lists' skin; only where SpeedView's pointers are set).
struct StepReduction {
  unsigned int max_f2_bits;    // float bits; non-negative floats order as unsigned ints
  unsigned int max_visc_bits;
  unsigned int max_v2_bits;
  int non_finite;              // sorted index + 1 of a particle with a non-finite derivative, 0 if none
};

template <int D>
struct SpeedView {
  const float* vel[D];  // null: no speed reduced
};

// `zone` (open boundaries, else null): only particles the forces move (and the boundary, whose
// density the continuity moves) set Δt and have their rates checked; parked ones add nothing.
template <int D>
__global__ void reduce_step(DerivView<D> der, SpeedView<D> sv, const std::uint8_t* zone, int nb, int n,
                            StepReduction* out) {
  float f2max = 0.f, vmax = 0.f, v2max = 0.f;
  for (int i = blockIdx.x * blockDim.x + threadIdx.x; i < n; i += gridDim.x * blockDim.x) {
    const std::uint8_t z = zone && i >= nb ? zone[i] : std::uint8_t(Zone::kFluid);
    if (is_parked(z)) continue;
    float f2 = 0.f, v2 = 0.f;
    for (int d = 0; d < D; ++d) f2 += der.acc[d][i] * der.acc[d][i];
    if (sv.vel[0])
      for (int d = 0; d < D; ++d) v2 += sv.vel[d][i] * sv.vel[d][i];
    const bool used = rates_integrated(i >= nb, z);
    if (used && (!isfinite(f2) || !isfinite(der.drho[i]))) atomicMax(&out->non_finite, i + 1);
    v2max = fmaxf(v2max, v2);
    if (i >= nb && used) {
      f2max = fmaxf(f2max, f2);
      vmax = fmaxf(vmax, der.visc_max[i]);
    }
  }
  for (int o = 16; o > 0; o >>= 1) {
    f2max = fmaxf(f2max, __shfl_xor_sync(0xffffffffu, f2max, o));
    vmax = fmaxf(vmax, __shfl_xor_sync(0xffffffffu, vmax, o));
    v2max = fmaxf(v2max, __shfl_xor_sync(0xffffffffu, v2max, o));
  }
  if ((threadIdx.x & 31) == 0) {
    if (isfinite(f2max)) atomicMax(&out->max_f2_bits, __float_as_uint(f2max));
    if (isfinite(vmax)) atomicMax(&out->max_visc_bits, __float_as_uint(vmax));
    // A non-finite speed makes the bound infinite: the lists are rebuilt, and the guard stops the run.
    atomicMax(&out->max_v2_bits, isfinite(v2max) ? __float_as_uint(v2max) : 0x7f800000u);
  }
}

// The step chosen on the device from the reductions (DtRule::decide), so that the integrator
// launches right behind reduce_step instead of after a round trip to the host: one wait a step.
enum StepChoiceFailure : int { kChoiceOk = 0, kChoiceNonFinite = 1, kChoiceFloor = 2 };
struct StepChoice {
  double dt;
  int limit;    // DtLimit
  int failure;  // StepChoiceFailure; the integrator then leaves the state as it is
};

// One thread.
__global__ inline void choose_step_on_device(const StepReduction* red, DtRule rule, double dt_cap, StepChoice* out) {
  const StepReduction r = *red;
  if (r.non_finite) {
    out->failure = kChoiceNonFinite;
    return;
  }
  const DtRule::Decision d =
      rule.decide(double(__uint_as_float(r.max_f2_bits)), double(__uint_as_float(r.max_visc_bits)), dt_cap);
  out->dt = d.dt;
  out->limit = int(d.limit);
  out->failure = d.below_floor ? kChoiceFloor : kChoiceOk;
}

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

// The Verlet step of physics/integration.hpp: the new state goes to *_new. Every lane reaches
// the end (no early return), where the step's largest move is reduced a warp at a time.
template <int D>
__global__ void verlet_update(IntegratorView<D> v, StateLimits<D> lim, const PrescribedMotion* motions, int nb, int n,
                              double t, const StepChoice* choice, bool euler, GuardRecord* rec) {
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
    for (int d = 0; d < D; ++d) {
      move2 += float((p[d] - v.pos[d][i]) * (p[d] - v.pos[d][i]));
      p[d] = lim.wrap(d, p[d]);
      v.pos_new[d][i] = p[d];
      v.vel_new[d][i] = u[d];
    }
    v.rho_new[i] = r;
    if (!parked) guard_check<D>(lim, i, p, u, r, phase_of(i, v.phase1_begin), rec);
  } else if (i < n) {
    v.rho_new[i] = boundary_density(st.density(v.rho[i], v.rho_old[i], v.drho[i]), float(lim.rho0));
    const std::uint16_t b = v.body[i];
    for (int d = 0; d < D; ++d) {
      const double dx = body_displacement(motions, b, t, st.dt, d);
      move2 += float(dx * dx);
      v.pos_new[d][i] = lim.wrap(d, v.pos[d][i] + dx);
      v.vel_new[d][i] = float(body_velocity(motions, b, t + st.dt, d));
    }
  }
  warp_max_to(&rec->max_move2_bits, move2);
}

// Symplectic predictor: *_old ← state n; state ← n + ½.
template <int D>
__global__ void symplectic_predict(IntegratorView<D> v, StateLimits<D> lim, const PrescribedMotion* motions, int nb,
                                   int n, double t, const StepChoice* choice) {
  const StepChoice c = *choice;
  if (c.failure != kChoiceOk) return;  // no step: the state stays the last good one
  const SymplecticStep st = SymplecticStep::make(c.dt);
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  for (int d = 0; d < D; ++d) {
    v.pos_old[d][i] = v.pos[d][i];
    v.vel_old[d][i] = v.vel[d][i];
  }
  v.rho_old[i] = v.rho[i];
  if (i >= nb) {
    const std::uint8_t z = zone_at(v, i);
    if (is_parked(z)) return;
    const bool forced = integrates_forces(z);
    for (int d = 0; d < D; ++d) {
      v.pos[d][i] = lim.wrap(d, st.predict_position(v.pos[d][i], v.vel[d][i]));
      if (forced) v.vel[d][i] = st.predict(v.vel[d][i], v.acc[d][i]);
    }
    if (forced) v.rho[i] = st.predict(v.rho[i], v.drho[i]);
  } else {
    v.rho[i] = boundary_density(st.predict(v.rho[i], v.drho[i]), float(lim.rho0));
    const std::uint16_t b = v.body[i];
    for (int d = 0; d < D; ++d) {
      v.pos[d][i] = lim.wrap(d, v.pos[d][i] + body_displacement(motions, b, t, 0.5 * st.dt, d));
      v.vel[d][i] = float(body_velocity(motions, b, t + 0.5 * st.dt, d));
    }
  }
}

// Symplectic corrector: the new state from *_old and the half-step derivatives, into *_new; the
// step's largest move (from state n) reduced as in verlet_update.
template <int D>
__global__ void symplectic_correct(IntegratorView<D> v, StateLimits<D> lim, const PrescribedMotion* motions, int nb,
                                   int n, double t, const StepChoice* choice, GuardRecord* rec) {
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
    for (int d = 0; d < D; ++d) {
      move2 += float((p[d] - v.pos_old[d][i]) * (p[d] - v.pos_old[d][i]));
      p[d] = lim.wrap(d, p[d]);
      v.pos_new[d][i] = p[d];
      v.vel_new[d][i] = u[d];
    }
    v.rho_new[i] = r;
    if (!parked) guard_check<D>(lim, i, p, u, r, phase_of(i, v.phase1_begin), rec);
  } else if (i < n) {
    v.rho_new[i] = boundary_density(st.correct(v.rho_old[i], v.drho[i]), float(lim.rho0));
    const std::uint16_t b = v.body[i];
    for (int d = 0; d < D; ++d) {
      const double dx = body_displacement(motions, b, t, st.dt, d);
      move2 += float(dx * dx);
      v.pos_new[d][i] = lim.wrap(d, v.pos_old[d][i] + dx);
      v.vel_new[d][i] = float(body_velocity(motions, b, t + st.dt, d));
    }
  }
  warp_max_to(&rec->max_move2_bits, move2);
}

// Diagnostics over fluid particles, accumulated in double.
struct DiagnosticsSums {
  double kinetic, mass, momentum[3];
  unsigned int max_density_error_bits;
};

template <int D>
struct VelocityView {
  const float* vel[D];
  const float* rho;
  const std::uint8_t* zone;  // open boundaries: only the fluid between the planes counts; else null
};

template <int D>
__global__ void diagnostics_kernel(VelocityView<D> v, int nb, int phase1_begin, int n, double mass0, double mass1,
                                   float rho00, float rho01, DiagnosticsSums* out) {
  const float* const* vel = v.vel;
  const float* rho = v.rho;
  double ke = 0, mom[3] = {0, 0, 0}, mass_sum = 0;
  float derr = 0.f;
  for (int i = nb + blockIdx.x * blockDim.x + threadIdx.x; i < n; i += gridDim.x * blockDim.x) {
    if (v.zone && !integrates_forces(v.zone[i])) continue;
    const bool one = i >= phase1_begin;
    const double mass = one ? mass1 : mass0;
    double v2 = 0;
    for (int d = 0; d < D; ++d) {
      const double u = vel[d][i];
      v2 += u * u;
      mom[d] += mass * u;
    }
    ke += 0.5 * mass * v2;
    mass_sum += mass;
    derr = fmaxf(derr, fabsf(rho[i] / (one ? rho01 : rho00) - 1.f));
  }
  for (int o = 16; o > 0; o >>= 1) {
    ke += __shfl_xor_sync(0xffffffffu, ke, o);
    mass_sum += __shfl_xor_sync(0xffffffffu, mass_sum, o);
    for (int d = 0; d < D; ++d) mom[d] += __shfl_xor_sync(0xffffffffu, mom[d], o);
    derr = fmaxf(derr, __shfl_xor_sync(0xffffffffu, derr, o));
  }
  if ((threadIdx.x & 31) == 0) {
    atomicAdd(&out->kinetic, ke);
    atomicAdd(&out->mass, mass_sum);
    for (int d = 0; d < D; ++d) atomicAdd(&out->momentum[d], mom[d]);
    atomicMax(&out->max_density_error_bits, __float_as_uint(derr));
  }
}

}  // namespace sph::cuda
