#pragma once
// The CUDA backend's open-boundary kernels (physics/open_boundary.hpp and the zone change of
// engine/particle_step.hpp; the CPU's loops are CpuSolver::extrapolate_buffers and
// open_boundary_pass). They run only in an open-boundary run.
#include "integrator_kernels.cuh"
#include "sph/engine/pair_params.hpp"

namespace sph::cuda {

// What the open-boundary kernels read and write of the particle state.
template <int D>
struct BufferView {
  double* pos[D];
  float* vel[D];
  float* vel_old[D];
  float* rho;
  float* rho_old;
  std::uint8_t* zone;
  const float4* near;   // offsets and pressure, as the pairs read them
  const float4* state;  // velocity and density
  const std::uint32_t* begin;
  int phase1_begin;
};

// Each buffer particle's extrapolated pressure (inlet) or velocity (outlet) from the Shepard sums
// of the fluid around its mirror point; the outlet's density from its prescribed pressure.
// Reads fluid particles (zone kFluid) only, writes buffer particles only.
template <class F>
__global__ void extrapolate_buffers(DeviceGrid<F::dim> g, BufferView<F::dim> v, PairParams<F> prm, TaitEos eos,
                                    OpenBoundaryPlanes planes, OutletPressure outlet, int nb, int n, float support2) {
  constexpr int D = F::dim;
  const int i = nb + blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  const std::uint8_t z = v.zone[i];
  if (!is_buffer(z)) return;
  int c[D];
  float o[D];
  for (int d = 0; d < D; ++d) {
    const double q = d == 0 ? mirror_x(planes, z, v.pos[0][i]) : v.pos[d][i];
    c[d] = g.coord(d, q);
    o[d] = float(q - (g.origin[d] + c[d] * g.cell_size[d]));
  }
  Vec<D> oa;
  for (int d = 0; d < D; ++d) oa[d] = o[d];
  MirrorSums<D> ms;
  for_each_neighbour_cell<D>(g, c, [&](int lin, const float* shift) {
    for (int species = 1; species < kSpecies<F>; ++species) {
      const std::uint32_t key = std::uint32_t(species) * std::uint32_t(g.stride) + std::uint32_t(lin);
      const std::uint32_t b0 = v.begin[key], b1 = v.begin[key + 1];
      for (std::uint32_t b = b0; b < b1; ++b) {
        if (!integrates_forces(v.zone[b])) continue;
        Vec<D> r;
        const float r2 = separation<D>(oa, shift, v.near[b], r);
        if (r2 >= support2) continue;
        const float4 st = v.state[b];
        add_mirror_neighbour(prm, eos, r2, st.w, species - 1, first_components<D>(st), ms);
      }
    }
  });
  if (!ms.enough()) return;
  Vec<D> vel;
  for (int d = 0; d < D; ++d) vel[d] = v.vel[d][i];
  buffer_state(prm, eos, outlet, ms, z, phase_of(i, v.phase1_begin), float(v.pos[D - 1][i]), vel, v.rho[i]);
  for (int d = 0; d < D; ++d) v.vel[d][i] = vel[d];
}

// After a step: each active fluid particle's zone change; for each inlet particle that entered
// the domain, a parked particle of its phase (of this step's sort: species sp's last key range)
// becomes an inlet particle at x - L. `claimed[sp]` counts the parked ones taken (zeroed before).
// A parked particle decides from its index, not its zone, so a slot being claimed is never read.
// Inlet particles, old and new, take the step's gain of their phase's fluctuation.
template <class F>
__global__ void open_boundary_kernel(BufferView<F::dim> v, OpenBoundaryPlanes planes, InletGains gains, int cells,
                                   int stride, int nb, int n, unsigned int* claimed, GuardRecord* rec) {
  constexpr int D = F::dim;
  const int i = nb + blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  const int ph = F::multiphase ? phase_of(i, v.phase1_begin) : 0;
  const int sp = 1 + ph;
  const std::uint32_t parked0 = v.begin[sp * stride + cells], parked1 = v.begin[sp * stride + cells + 1];
  if (std::uint32_t(i) >= parked0 && std::uint32_t(i) < parked1) return;
  if (!change_zone(planes, v.zone[i], v.pos[0][i], v.vel[0][i], gains.of[ph])) return;
  const unsigned int k = atomicAdd(&claimed[sp], 1u);
  if (parked0 + k >= parked1) {
    if (atomicCAS(&rec->code, 0, kGuardBudget) == 0) {
      rec->particle = ph;
      rec->value = double(parked1 - parked0);
    }
    return;
  }
  spawn_inlet_particle<D>(v.pos, v.vel, v.vel_old, v.rho, v.rho_old, v.zone, std::size_t(i), std::size_t(parked0 + k),
                          planes.length, gains.of[ph]);
}

}  // namespace sph::cuda
