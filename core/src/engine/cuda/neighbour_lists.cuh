#pragma once
// Verlet neighbour lists for the CUDA backend (issue 3). Walking the 3^D cells of side 2h screens
// ~1,100 candidates for ~170 neighbours in 3D (72 for 24 in 2D), and on a GPU the pair law then
// runs on nearly every candidate: a warp's 32 lanes sit in one or two cells, so some lane almost
// always has the candidate inside its support while the others idle. A list of each particle's
// neighbours within 2h + skin, built when the particles are sorted, lets the passes run the pair
// law on true neighbours (and the skin's few) only, with every lane busy; it stays valid until
// some particle may have moved skin/2 since it was built (the solver keeps that bound), so the
// sort and the screening run once every several steps instead of every step (Verlet 1967;
// the "neighbour list with skin" of molecular dynamics, as GPUSPH uses it).
//
// Layout: entry k of particle a at entry[k·n + a], so a warp reading its k-th entries reads one
// coalesced line. Each entry is b | code << 26, where code holds the cell offset (δx, δy, δz) ∈
// {-1, 0, 1}^D of b's cell from a's, 2 bits an axis: with the cell-relative offsets of
// cell_list.hpp, r_ab = o_a − δ·cell_size − o_b, exactly as in the cell loops, periodic images
// included.
#include <cuda_runtime.h>

#include <cstdint>

#include "cells.cuh"

namespace sph::cuda {

constexpr int kListIndexBits = 26;
constexpr std::uint32_t kListIndexMask = (1u << kListIndexBits) - 1;
constexpr long kListMaxParticles = long(kListIndexMask) + 1;

struct NeighbourListView {
  const std::uint32_t* entry = nullptr;  // null: the passes walk cells
  const std::uint32_t* count = nullptr;  // entries of each particle
  int n = 0;                             // the stride between a particle's entries
};

template <int D>
__device__ __forceinline__ std::uint32_t list_entry(int b, const float* shift) {
  std::uint32_t code = 0;
  for (int d = 0; d < D; ++d) {
    const std::uint32_t delta1 = shift[d] < 0.f ? 2u : (shift[d] > 0.f ? 0u : 1u);  // shift = −δ·cell_size
    code |= delta1 << (2 * d);
  }
  return std::uint32_t(b) | (code << kListIndexBits);
}

// b and the shift −δ·cell_size of list entry e; cell_size in float, as the cell loops round it.
template <int D>
__device__ __forceinline__ int list_neighbour(std::uint32_t e, const float* cell_size, float* shift) {
  const std::uint32_t code = e >> kListIndexBits;
  for (int d = 0; d < D; ++d) shift[d] = -float(int((code >> (2 * d)) & 3u) - 1) * cell_size[d];
  return int(e & kListIndexMask);
}

// The sort species of sorted index b (species-major order: boundary, phase 0, phase 1).
__device__ __forceinline__ int species_at(int b, int nb, int phase1_begin) {
  return b < nb ? 0 : 1 + phase_of(b, phase1_begin);
}

// Visits the neighbours of particle a: visit(b, shift, species). Cell loops when the list is
// off (species from `first_species` on), list entries otherwise.
template <class F, class Visit>
__device__ __forceinline__ void for_each_candidate(const DeviceGrid<F::dim>& g, const StateView<F::dim>& s,
                                                   const NeighbourListView& list, int a, const int* c, int nb,
                                                   int first_species, Visit&& visit) {
  constexpr int D = F::dim;
  if (list.entry) {
    float cs[D];
    for (int d = 0; d < D; ++d) cs[d] = float(g.cell_size[d]);
    const int count = int(list.count[a]);
    for (int k = 0; k < count; ++k) {
      float shift[D];
      const int b = list_neighbour<D>(__ldg(&list.entry[std::size_t(k) * std::size_t(list.n) + std::size_t(a)]), cs,
                                      shift);
      visit(b, static_cast<const float*>(shift), species_at(b, nb, s.phase1_begin));
    }
    return;
  }
  for_each_neighbour_cell<D>(g, c, [&](int lin, const float* shift) {
    for (int species = first_species; species < kSpecies<F>; ++species) {
      const std::uint32_t key = std::uint32_t(species) * std::uint32_t(g.stride) + std::uint32_t(lin);
      const std::uint32_t b0 = s.begin[key], b1 = s.begin[key + 1];
      for (std::uint32_t b = b0; b < b1; ++b) visit(int(b), shift, species);
    }
  });
}

// Max of a non-negative float over a block's lanes into *bits (float bits order as unsigned
// ints): one atomic a warp. Every lane of the warp must call it.
__device__ __forceinline__ void warp_max_to(unsigned int* bits, float v) {
  for (int o = 16; o > 0; o >>= 1) v = fmaxf(v, __shfl_xor_sync(0xffffffffu, v, o));
  if ((threadIdx.x & 31) == 0 && v > 0.f) atomicMax(bits, __float_as_uint(v));
}

// Each particle's neighbours within `radius2` (= (2h + skin)²) from the cells, which must have a
// side of at least 2h + skin: boundary particles list fluid neighbours only (the boundary pass
// reads no other), fluid particles every one. Lists longer than `cap` are cut there; the longest
// count goes to *max_count so the solver can grow the lists and build again.
template <class F>
__global__ void build_neighbour_lists(DeviceGrid<F::dim> g, StateView<F::dim> s, int nb, int n, float radius2, int cap,
                                      std::uint32_t* entry, std::uint32_t* count, unsigned int* max_count) {
  constexpr int D = F::dim;
  const int a = blockIdx.x * blockDim.x + threadIdx.x;
  int k = 0;
  if (a < n) {
    int c[D];
    for (int d = 0; d < D; ++d) c[d] = s.cell[d][a];
    const Vec<D> oa = first_components<D>(s.near[a]);
    for_each_neighbour_cell<D>(g, c, [&](int lin, const float* shift) {
      for (int species = a < nb ? 1 : 0; species < kSpecies<F>; ++species) {
        const std::uint32_t key = std::uint32_t(species) * std::uint32_t(g.stride) + std::uint32_t(lin);
        const std::uint32_t b0 = s.begin[key], b1 = s.begin[key + 1];
        for (std::uint32_t b = b0; b < b1; ++b) {
          Vec<D> r;
          const float r2 = separation<D>(oa, shift, __ldg(&s.near[b]), r);
          if (r2 < radius2 && int(b) != a) {
            if (k < cap) entry[std::size_t(k) * std::size_t(n) + std::size_t(a)] = list_entry<D>(int(b), shift);
            ++k;
          }
        }
      }
    });
    count[a] = std::uint32_t(k < cap ? k : cap);
  }
  const unsigned int longest = __reduce_max_sync(0xffffffffu, unsigned(k));
  if ((threadIdx.x & 31) == 0) atomicMax(max_count, longest);
}

}  // namespace sph::cuda
