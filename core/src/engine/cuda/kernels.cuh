#pragma once
// The CUDA backend's kernels. Like the OpenMP loops, they own iteration and memory only: every
// formula comes from core/include/sph/physics/. Particles are sorted species-major
// (key = species·stride + cell; species 0 = boundary, 1 + phase = fluid of that phase), so boundary
// particles are [0, nb), phase 0 [nb, phase1_begin) and phase 1 [phase1_begin, n): a warp mostly
// holds one species, each neighbour cell is one range per species, and a particle's phase is
// known from its index without being stored.
#include <cuda_runtime.h>

#include <cstdint>

#include "sph/physics/fluid_interaction.hpp"
#include "sph/physics/integration.hpp"
#include "sph/physics/open_boundary.hpp"

namespace sph::cuda {

template <int D>
struct DeviceGrid {
  double origin[D];
  double cell_size[D];
  int n[D];
  bool periodic[D];
  int cells;
  // Keys per species: cells, or cells + 1 in an open-boundary run, whose parked particles take
  // each species' last key (species·stride + cells), past its cells: no neighbour loop sees them.
  int stride;

  SPH_HD int coord(int d, double x) const {
    int c = int(floor((x - origin[d]) / cell_size[d]));
    return c < 0 ? 0 : (c >= n[d] ? n[d] - 1 : c);
  }
  SPH_HD int linear(const int* c) const {
    int idx = c[D - 1];
    for (int d = D - 2; d >= 0; --d) idx = idx * n[d] + c[d];
    return idx;
  }
};

// Raw pointers of the particle state a kernel reads (STYLE.md #5: one view, not dozens of
// positional arguments).
// `near` and `state` pack what a pair needs of a neighbour into two 16-byte loads:
// near = (offset x, y, z, pressure), state = (velocity x, y, z, density); z is 0 in 2D.
template <int D>
struct StateView {
  const double* pos[D];
  const float* vel[D];
  const float* rho;
  const int* cell[D];
  const float4* near;
  const float4* state;
  const std::uint32_t* begin;  // species·stride + 1
  int phase1_begin;            // first index of phase 1 (n with one phase)
  const std::uint8_t* zone;    // open boundaries: parked particles skip the passes; else null
};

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

// Species in the sort keys: boundary, then one per fluid phase.
template <class F>
constexpr int kSpecies = F::multiphase ? 1 + kMaxPhases : 2;

__device__ __forceinline__ int phase_of(int i, int phase1_begin) { return i >= phase1_begin ? 1 : 0; }

constexpr int kBlock = 256;
inline int blocks_for(long n) { return int((n + kBlock - 1) / kBlock); }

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
// packed as the pairs read them.
template <class F>
__global__ void offsets_and_pressure(DeviceGrid<F::dim> g, OffsetView<F::dim> v, TaitEos eos, PairParams<F> prm,
                                     int nb, int phase1_begin, int n) {
  constexpr int D = F::dim;
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  float o[3] = {0.f, 0.f, 0.f}, u[3] = {0.f, 0.f, 0.f};
  for (int d = 0; d < D; ++d) {
    const double x = v.pos[d][i];
    const int c = g.coord(d, x);
    v.cell[d][i] = c;
    o[d] = float(x - (g.origin[d] + c * g.cell_size[d]));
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

// Visits the neighbour cells of cell `c`: visit(lin, shift) with shift[d] = -δ_d·cell_size_d.
template <int D, class Visit>
__device__ __forceinline__ void for_each_neighbour_cell(const DeviceGrid<D>& g, const int* c, Visit&& visit) {
  int nb[D];
  float shift[D];
  // Sets axis d to the neighbour at offset delta; false when it lies past a closed edge.
  auto axis = [&](int d, int delta) {
    int cc = c[d] + delta;
    if (cc < 0 || cc >= g.n[d]) {
      if (!g.periodic[d]) return false;
      cc = cc < 0 ? cc + g.n[d] : cc - g.n[d];
    }
    nb[d] = cc;
    shift[d] = -float(delta * g.cell_size[d]);
    return true;
  };
  const int dz_lo = D == 3 ? -1 : 0, dz_hi = D == 3 ? 1 : 0;
  for (int dz = dz_lo; dz <= dz_hi; ++dz) {
    if (D == 3 && !axis(D - 1, dz)) continue;
    for (int dy = -1; dy <= 1; ++dy) {
      if (!axis(1, dy)) continue;
      for (int dx = -1; dx <= 1; ++dx)
        if (axis(0, dx)) visit(g.linear(nb), static_cast<const float*>(shift));
    }
  }
}

// The first D components of a packed float4 (offset or velocity).
template <int D>
__device__ __forceinline__ Vec<D> first_components(const float4 v) {
  const float c[3] = {v.x, v.y, v.z};
  Vec<D> r;
  for (int d = 0; d < D; ++d) r[d] = c[d];
  return r;
}

// r_ab from the offsets of a and of a neighbour in a cell shifted by `shift`; returns r².
template <int D>
__device__ __forceinline__ float separation(const Vec<D>& oa, const float* shift, const float4 near_b, Vec<D>& r) {
  const Vec<D> ob = first_components<D>(near_b);
  float r2 = 0.f;
  for (int d = 0; d < D; ++d) {
    r[d] = oa[d] + shift[d] - ob[d];
    r2 += r[d] * r[d];
  }
  return r2;
}

// Boundary particles [0, nb): continuity from fluid neighbours and (laminar) no-slip velocity.
template <class F>
__global__ void boundary_pass(DeviceGrid<F::dim> g, StateView<F::dim> s, PairParams<F> prm, int nb, float support2,
                              DerivView<F::dim> out) {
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
  for_each_neighbour_cell<D>(g, c, [&](int lin, const float* shift) {
    for (int species = 1; species < kSpecies<F>; ++species) {
      const std::uint32_t key = std::uint32_t(species) * std::uint32_t(g.stride) + std::uint32_t(lin);
      const std::uint32_t b0 = s.begin[key], b1 = s.begin[key + 1];
      for (std::uint32_t b = b0; b < b1; ++b) {
        Vec<D> r;
        const float r2 = separation<D>(oa, shift, __ldg(&s.near[b]), r);
        if (r2 >= support2) continue;
        const float4 st = __ldg(&s.state[b]);
        const Vec<D> vb = first_components<D>(st);
        drho += gather_boundary_pair<F>(prm, r, r2, va - vb, rho_a, st.w, species - 1);
        if constexpr (F::laminar) no_slip_pair<F>(prm, r2, vb, ns);
      }
    }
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

// Fluid particles [nb, n): momentum and continuity from every neighbour (and the terms the
// scene's features add).
template <class F>
__global__ void fluid_pass(DeviceGrid<F::dim> g, StateView<F::dim> s, PairParams<F> prm, Vec<F::dim> gravity, int nb,
                           int n, float support2, DerivView<F::dim> out) {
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
  for_each_neighbour_cell<D>(g, c, [&](int lin, const float* shift) {
    for (int species = 0; species < kSpecies<F>; ++species) {
      const std::uint32_t key = std::uint32_t(species) * std::uint32_t(g.stride) + std::uint32_t(lin);
      const std::uint32_t b0 = s.begin[key], b1 = s.begin[key + 1];
      const bool b_fluid = species > 0;
      for (std::uint32_t b = b0; b < b1; ++b) {
        const float4 nb4 = __ldg(&s.near[b]);
        Neighbour<D> nbr;
        nbr.r2 = separation<D>(oa, shift, nb4, nbr.r);
        if (nbr.r2 >= support2 || int(b) == a) continue;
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
          if (b_fluid) gather_prepass_terms<F>(prm, sa, nbr, pre_a, prepass_of<F>(out, int(b)), acc);
        }
      }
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

// Reductions for Δt and the guard: max |f|², max visc over fluid; any non-finite derivative.
struct StepReduction {
  unsigned int max_f2_bits;    // float bits; non-negative floats order as unsigned ints
  unsigned int max_visc_bits;
  int non_finite;              // sorted index + 1 of a particle with a non-finite derivative, 0 if none
};

// `zone` (open boundaries, else null): only particles the forces move set Δt; parked ones are
// not checked.
template <int D>
__global__ void reduce_step(DerivView<D> der, const std::uint8_t* zone, int nb, int n, StepReduction* out) {
  float f2max = 0.f, vmax = 0.f;
  for (int i = blockIdx.x * blockDim.x + threadIdx.x; i < n; i += gridDim.x * blockDim.x) {
    const std::uint8_t z = zone && i >= nb ? zone[i] : std::uint8_t(Zone::kFluid);
    if (is_parked(z)) continue;
    float f2 = 0.f;
    for (int d = 0; d < D; ++d) f2 += der.acc[d][i] * der.acc[d][i];
    if (!isfinite(f2) || !isfinite(der.drho[i])) atomicMax(&out->non_finite, i + 1);
    if (i >= nb && integrates_forces(z)) {
      f2max = fmaxf(f2max, f2);
      vmax = fmaxf(vmax, der.visc_max[i]);
    }
  }
  for (int o = 16; o > 0; o >>= 1) {
    f2max = fmaxf(f2max, __shfl_xor_sync(0xffffffffu, f2max, o));
    vmax = fmaxf(vmax, __shfl_xor_sync(0xffffffffu, vmax, o));
  }
  if ((threadIdx.x & 31) == 0) {
    if (isfinite(f2max)) atomicMax(&out->max_f2_bits, __float_as_uint(f2max));
    if (isfinite(vmax)) atomicMax(&out->max_visc_bits, __float_as_uint(vmax));
  }
}

// What the guard found in a new state: the first failure code wins (check_state's codes);
// particle is the sorted index.
struct GuardRecord {
  int code;
  int particle;
  double value;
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

// The Verlet step of physics/integration.hpp: the new state goes to *_new.
template <int D>
__global__ void verlet_update(IntegratorView<D> v, StateLimits<D> lim, const PrescribedMotion* motions, int nb, int n,
                              double t, VerletStep st, GuardRecord* rec) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  if (i >= nb) {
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
      p[d] = lim.wrap(d, p[d]);
      v.pos_new[d][i] = p[d];
      v.vel_new[d][i] = u[d];
    }
    v.rho_new[i] = r;
    if (!parked) guard_check<D>(lim, i, p, u, r, phase_of(i, v.phase1_begin), rec);
  } else {
    v.rho_new[i] = boundary_density(st.density(v.rho[i], v.rho_old[i], v.drho[i]), float(lim.rho0));
    const std::uint16_t b = v.body[i];
    for (int d = 0; d < D; ++d) {
      v.pos_new[d][i] = lim.wrap(d, v.pos[d][i] + body_displacement(motions, b, t, st.dt, d));
      v.vel_new[d][i] = float(body_velocity(motions, b, t + st.dt, d));
    }
  }
}

// Symplectic predictor: *_old ← state n; state ← n + ½.
template <int D>
__global__ void symplectic_predict(IntegratorView<D> v, StateLimits<D> lim, const PrescribedMotion* motions, int nb,
                                   int n, double t, SymplecticStep st) {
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

// Symplectic corrector: the new state from *_old and the half-step derivatives, into *_new.
template <int D>
__global__ void symplectic_correct(IntegratorView<D> v, StateLimits<D> lim, const PrescribedMotion* motions, int nb,
                                   int n, double t, SymplecticStep st, GuardRecord* rec) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  if (i >= nb) {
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
      p[d] = lim.wrap(d, p[d]);
      v.pos_new[d][i] = p[d];
      v.vel_new[d][i] = u[d];
    }
    v.rho_new[i] = r;
    if (!parked) guard_check<D>(lim, i, p, u, r, phase_of(i, v.phase1_begin), rec);
  } else {
    v.rho_new[i] = boundary_density(st.correct(v.rho_old[i], v.drho[i]), float(lim.rho0));
    const std::uint16_t b = v.body[i];
    for (int d = 0; d < D; ++d) {
      v.pos_new[d][i] = lim.wrap(d, v.pos_old[d][i] + body_displacement(motions, b, t, st.dt, d));
      v.vel_new[d][i] = float(body_velocity(motions, b, t + st.dt, d));
    }
  }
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
