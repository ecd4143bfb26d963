#pragma once
// What every CUDA kernel shares: the cell grid, the view of the sorted particle state, and the
// walk over a cell's neighbour cells. Particles are sorted species-major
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

// Raw pointers of the particle state a kernel reads (one view, not dozens of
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


// Species in the sort keys: boundary, then one per fluid phase.
template <class F>
constexpr int kSpecies = F::multiphase ? 1 + kMaxPhases : 2;

__device__ __forceinline__ int phase_of(int i, int phase1_begin) { return i >= phase1_begin ? 1 : 0; }

constexpr int kBlock = 256;
inline int blocks_for(long n) { return int((n + kBlock - 1) / kBlock); }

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

}  // namespace sph::cuda
