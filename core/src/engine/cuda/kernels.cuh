#pragma once
// The CUDA backend's kernels. Like the OpenMP loops, they own iteration and memory only: every
// formula comes from core/include/sph/physics/. Particles are sorted kind-major
// (key = kind·cells + cell), so boundary particles are [0, nb) and fluid [nb, n): a warp holds
// one kind, and each neighbour cell is a boundary range and a fluid range of known kind.
#include <cuda_runtime.h>

#include <cstdint>

#include "sph/physics/fluid_interaction.hpp"

namespace sph::cuda {

template <int D>
struct DeviceGrid {
  double origin[D];
  double cell_size[D];
  int n[D];
  bool periodic[D];
  int cells;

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
  const float* pressure;
  const float* off[D];
  const int* cell[D];
  const float4* near;
  const float4* state;
  const std::uint32_t* begin;  // 2·cells + 1
};

template <int D>
struct DerivView {
  float* acc[D];
  float* drho;
  float* visc_max;
  float* wall_vel[D];  // laminar only
};

constexpr int kBlock = 256;
inline int blocks_for(long n) { return int((n + kBlock - 1) / kBlock); }

template <int D>
__global__ void compute_keys(DeviceGrid<D> g, StateView<D> s, const std::uint8_t* kind, int n,
                             std::uint32_t* keys, std::uint32_t* idx) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  int c[D];
  for (int d = 0; d < D; ++d) c[d] = g.coord(d, s.pos[d][i]);
  keys[i] = std::uint32_t(kind[i]) * std::uint32_t(g.cells) + std::uint32_t(g.linear(c));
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
  float* off[D];
  int* cell[D];
  float* pressure;
  float4* near;
  float4* state;
};

// Cell-relative offsets (see cell_list.hpp), pressure from the EOS, and the packed copies.
template <int D>
__global__ void offsets_and_pressure(DeviceGrid<D> g, OffsetView<D> v, TaitEos eos, int n) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  float o[3] = {0.f, 0.f, 0.f}, u[3] = {0.f, 0.f, 0.f};
  for (int d = 0; d < D; ++d) {
    const double x = v.pos[d][i];
    const int c = g.coord(d, x);
    v.cell[d][i] = c;
    o[d] = float(x - (g.origin[d] + c * g.cell_size[d]));
    v.off[d][i] = o[d];
    u[d] = v.vel[d][i];
  }
  const float rho = v.rho[i];
  const float p = eos.pressure(rho);
  v.pressure[i] = p;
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

// Boundary particles [0, nb): continuity from fluid neighbours and (laminar) no-slip velocity.
template <class F>
__global__ void boundary_pass(DeviceGrid<F::dim> g, StateView<F::dim> s, PairParams<F> prm, int nb, float support2,
                              DerivView<F::dim> out) {
  constexpr int D = F::dim;
  const int a = blockIdx.x * blockDim.x + threadIdx.x;
  if (a >= nb) return;
  int c[D];
  float oa[D];
  Vec<D> va;
  for (int d = 0; d < D; ++d) {
    c[d] = s.cell[d][a];
    oa[d] = s.off[d][a];
    va[d] = s.vel[d][a];
  }
  float drho = 0.f;
  NoSlipAccumulator<D> ns;
  const std::uint32_t fluid_base = std::uint32_t(g.cells);
  for_each_neighbour_cell<D>(g, c, [&](int lin, const float* shift) {
    const std::uint32_t b0 = s.begin[fluid_base + lin], b1 = s.begin[fluid_base + lin + 1];
    for (std::uint32_t b = b0; b < b1; ++b) {
      const float4 nbp = __ldg(&s.near[b]);
      const float nbo[3] = {nbp.x, nbp.y, nbp.z};
      Vec<D> r;
      float r2 = 0.f;
      for (int d = 0; d < D; ++d) {
        r[d] = oa[d] + shift[d] - nbo[d];
        r2 += r[d] * r[d];
      }
      if (r2 >= support2) continue;
      const float4 st = __ldg(&s.state[b]);
      const float stv[3] = {st.x, st.y, st.z};
      Vec<D> vb;
      for (int d = 0; d < D; ++d) vb[d] = stv[d];
      drho += boundary_fluid_pair<F>(prm, r, r2, va - vb);
      if constexpr (F::laminar) no_slip_pair<F>(prm, r2, vb, ns);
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

// Fluid particles [nb, n): momentum and continuity from every neighbour.
template <class F>
__global__ void fluid_pass(DeviceGrid<F::dim> g, StateView<F::dim> s, PairParams<F> prm, Vec<F::dim> gravity, int nb,
                           int n, float support2, DerivView<F::dim> out) {
  constexpr int D = F::dim;
  const int a = nb + blockIdx.x * blockDim.x + threadIdx.x;
  if (a >= n) return;
  int c[D];
  float oa[D];
  ParticleState<D> sa;
  for (int d = 0; d < D; ++d) {
    c[d] = s.cell[d][a];
    oa[d] = s.off[d][a];
    sa.vel[d] = s.vel[d][a];
  }
  sa.rho = s.rho[a];
  sa.pressure = s.pressure[a];
  FluidAccumulator<D> acc;
  for_each_neighbour_cell<D>(g, c, [&](int lin, const float* shift) {
    for (int kind = 0; kind < 2; ++kind) {
      const std::uint32_t key = std::uint32_t(kind) * std::uint32_t(g.cells) + std::uint32_t(lin);
      const std::uint32_t b0 = s.begin[key], b1 = s.begin[key + 1];
      const bool b_fluid = kind == 1;
      for (std::uint32_t b = b0; b < b1; ++b) {
        const float4 nb = __ldg(&s.near[b]);
        const float nbo[3] = {nb.x, nb.y, nb.z};
        Vec<D> r;
        float r2 = 0.f;
        for (int d = 0; d < D; ++d) {
          r[d] = oa[d] + shift[d] - nbo[d];
          r2 += r[d] * r[d];
        }
        if (r2 >= support2 || int(b) == a) continue;
        const float4 st = __ldg(&s.state[b]);
        const float stv[3] = {st.x, st.y, st.z};
        ParticleState<D> sb;
        for (int d = 0; d < D; ++d) sb.vel[d] = stv[d];
        sb.rho = st.w;
        sb.pressure = nb.w;
        if constexpr (F::laminar) {
          if (!b_fluid) {
            Vec<D> vw;
            for (int d = 0; d < D; ++d) vw[d] = out.wall_vel[d][b];
            fluid_pair<F>(prm, r, r2, sa, sb, false, acc, &vw);
            continue;
          }
        }
        fluid_pair<F>(prm, r, r2, sa, sb, b_fluid, acc);
      }
    }
  });
  for (int d = 0; d < D; ++d) out.acc[d][a] = acc.acc[d] + gravity[d];
  out.drho[a] = acc.drho;
  out.visc_max[a] = acc.visc_max;
}

// Reductions for Δt and the guard: max |f|², max visc over fluid; any non-finite derivative.
struct StepReduction {
  unsigned int max_f2_bits;    // float bits; non-negative floats order as unsigned ints
  unsigned int max_visc_bits;
  int non_finite;              // sorted index + 1 of a particle with a non-finite derivative, 0 if none
};

template <int D>
__global__ void reduce_step(DerivView<D> der, int nb, int n, StepReduction* out) {
  float f2max = 0.f, vmax = 0.f;
  for (int i = blockIdx.x * blockDim.x + threadIdx.x; i < n; i += gridDim.x * blockDim.x) {
    float f2 = 0.f;
    for (int d = 0; d < D; ++d) f2 += der.acc[d][i] * der.acc[d][i];
    if (!isfinite(f2) || !isfinite(der.drho[i])) atomicMax(&out->non_finite, i + 1);
    if (i >= nb) {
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

// What the guard found in a new state: the first failure code wins (1 non-finite, 2 density,
// 3 left the domain); particle is the sorted index.
struct GuardRecord {
  int code;
  int particle;
  float value;
};

template <int D>
struct GuardParams {
  double lo[D], hi[D];
  bool periodic[D];
  float rho0;
  float max_density_error;
};

template <int D>
__device__ __forceinline__ void guard_check(const GuardParams<D>& gp, int i, const double* pos, const float* vel,
                                            float rho, GuardRecord* rec) {
  bool finite = isfinite(rho);
  for (int d = 0; d < D; ++d) finite = finite && isfinite(pos[d]) && isfinite(vel[d]);
  int code = 0;
  float value = 0.f;
  if (!finite) {
    code = 1;
  } else if (fabsf(rho / gp.rho0 - 1.f) > gp.max_density_error) {
    code = 2;
    value = fabsf(rho / gp.rho0 - 1.f);
  } else {
    for (int d = 0; d < D; ++d)
      if (!gp.periodic[d] && (pos[d] < gp.lo[d] || pos[d] > gp.hi[d])) {
        code = 3;
        value = float(pos[d]);
      }
  }
  if (code && atomicCAS(&rec->code, 0, code) == 0) {
    rec->particle = i;
    rec->value = value;
  }
}

// Prescribed motion of boundary bodies (constant velocity between start and stop).
struct DeviceMotion {
  double velocity[3];
  double start, stop;
};

__device__ __forceinline__ double body_displacement(const DeviceMotion* m, std::uint16_t body, double t, double dt, int d) {
  if (body == 0) return 0.0;
  const DeviceMotion& mo = m[body - 1];
  const double a = fmax(t, mo.start), b = fmin(t + dt, mo.stop);
  return b > a ? mo.velocity[d] * (b - a) : 0.0;
}
__device__ __forceinline__ double body_velocity(const DeviceMotion* m, std::uint16_t body, double t, int d) {
  if (body == 0) return 0.0;
  const DeviceMotion& mo = m[body - 1];
  return (t < mo.start || t >= mo.stop) ? 0.0 : mo.velocity[d];
}

template <int D>
__device__ __forceinline__ double wrap(const GuardParams<D>& gp, int d, double x) {
  if (!gp.periodic[d]) return x;
  const double len = gp.hi[d] - gp.lo[d];
  if (x < gp.lo[d]) return x + len;
  if (x >= gp.hi[d]) return x - len;
  return x;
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
};

// Verlet (see cpu_solver.hpp for the equations): the new state goes to *_new.
template <int D>
__global__ void verlet_update(IntegratorView<D> v, GuardParams<D> gp, const DeviceMotion* motions, int nb, int n,
                              double t, double dt, bool euler, GuardRecord* rec) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  const float dtf = float(dt), dt2 = float(2 * dt), half_dt2 = float(0.5 * dt * dt);
  if (i >= nb) {
    double p[D];
    float u[D];
    for (int d = 0; d < D; ++d) {
      const float a = v.acc[d][i];
      p[d] = wrap(gp, d, v.pos[d][i] + dt * v.vel[d][i] + double(half_dt2 * a));
      u[d] = euler ? v.vel[d][i] + dtf * a : v.vel_old[d][i] + dt2 * a;
      v.pos_new[d][i] = p[d];
      v.vel_new[d][i] = u[d];
    }
    const float r = euler ? v.rho[i] + dtf * v.drho[i] : v.rho_old[i] + dt2 * v.drho[i];
    v.rho_new[i] = r;
    guard_check<D>(gp, i, p, u, r, rec);
  } else {
    const float rn = euler ? v.rho[i] + dtf * v.drho[i] : v.rho_old[i] + dt2 * v.drho[i];
    v.rho_new[i] = fmaxf(rn, gp.rho0);
    const std::uint16_t b = v.body[i];
    for (int d = 0; d < D; ++d) {
      v.pos_new[d][i] = wrap(gp, d, v.pos[d][i] + body_displacement(motions, b, t, dt, d));
      v.vel_new[d][i] = float(body_velocity(motions, b, t + dt, d));
    }
  }
}

// Symplectic predictor: *_old ← state n; state ← n + ½.
template <int D>
__global__ void symplectic_predict(IntegratorView<D> v, GuardParams<D> gp, const DeviceMotion* motions, int nb, int n,
                                   double t, double dt) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  const float hdt = float(0.5 * dt);
  for (int d = 0; d < D; ++d) {
    v.pos_old[d][i] = v.pos[d][i];
    v.vel_old[d][i] = v.vel[d][i];
  }
  v.rho_old[i] = v.rho[i];
  if (i >= nb) {
    for (int d = 0; d < D; ++d) {
      v.pos[d][i] = wrap(gp, d, v.pos[d][i] + double(hdt) * v.vel[d][i]);
      v.vel[d][i] += hdt * v.acc[d][i];
    }
    v.rho[i] += hdt * v.drho[i];
  } else {
    v.rho[i] = fmaxf(v.rho[i] + hdt * v.drho[i], gp.rho0);
    const std::uint16_t b = v.body[i];
    for (int d = 0; d < D; ++d) {
      v.pos[d][i] = wrap(gp, d, v.pos[d][i] + body_displacement(motions, b, t, 0.5 * dt, d));
      v.vel[d][i] = float(body_velocity(motions, b, t + 0.5 * dt, d));
    }
  }
}

// Symplectic corrector: the new state from *_old and the half-step derivatives, into *_new.
template <int D>
__global__ void symplectic_correct(IntegratorView<D> v, GuardParams<D> gp, const DeviceMotion* motions, int nb, int n,
                                   double t, double dt, GuardRecord* rec) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  const float dtf = float(dt);
  if (i >= nb) {
    double p[D];
    float u[D];
    for (int d = 0; d < D; ++d) {
      u[d] = v.vel_old[d][i] + dtf * v.acc[d][i];
      p[d] = wrap(gp, d, v.pos_old[d][i] + 0.5 * dt * (double(v.vel_old[d][i]) + u[d]));
      v.pos_new[d][i] = p[d];
      v.vel_new[d][i] = u[d];
    }
    const float r = v.rho_old[i] + dtf * v.drho[i];
    v.rho_new[i] = r;
    guard_check<D>(gp, i, p, u, r, rec);
  } else {
    v.rho_new[i] = fmaxf(v.rho_old[i] + dtf * v.drho[i], gp.rho0);
    const std::uint16_t b = v.body[i];
    for (int d = 0; d < D; ++d) {
      v.pos_new[d][i] = wrap(gp, d, v.pos_old[d][i] + body_displacement(motions, b, t, dt, d));
      v.vel_new[d][i] = float(body_velocity(motions, b, t + dt, d));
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
};

template <int D>
__global__ void diagnostics_kernel(VelocityView<D> v, int nb, int n, double mass, float rho0, DiagnosticsSums* out) {
  const float* const* vel = v.vel;
  const float* rho = v.rho;
  double ke = 0, mom[3] = {0, 0, 0};
  float derr = 0.f;
  for (int i = nb + blockIdx.x * blockDim.x + threadIdx.x; i < n; i += gridDim.x * blockDim.x) {
    double v2 = 0;
    for (int d = 0; d < D; ++d) {
      const double u = vel[d][i];
      v2 += u * u;
      mom[d] += mass * u;
    }
    ke += 0.5 * mass * v2;
    derr = fmaxf(derr, fabsf(rho[i] / rho0 - 1.f));
  }
  for (int o = 16; o > 0; o >>= 1) {
    ke += __shfl_xor_sync(0xffffffffu, ke, o);
    for (int d = 0; d < D; ++d) mom[d] += __shfl_xor_sync(0xffffffffu, mom[d], o);
    derr = fmaxf(derr, __shfl_xor_sync(0xffffffffu, derr, o));
  }
  if ((threadIdx.x & 31) == 0) {
    atomicAdd(&out->kinetic, ke);
    for (int d = 0; d < D; ++d) atomicAdd(&out->momentum[d], mom[d]);
    atomicMax(&out->max_density_error_bits, __float_as_uint(derr));
  }
}

}  // namespace sph::cuda
