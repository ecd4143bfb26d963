#pragma once
// Maxima over a block's threads, one atomic a block for each. One a warp, on one address, makes
// 40,000 atomics a kernel at 1.3M particles, all queued at the one L2 slice that holds it; one a
// block makes 5,000.
#include <cuda_runtime.h>

#include "cells.cuh"

namespace sph::cuda {

// N non-negative float maxima, each to its target's bits (non-negative floats order as unsigned
// ints; a null target is skipped). NaN lanes drop out (fmaxf); +inf stays.
template <int N>
struct BlockMax {
  unsigned int* target[N];
  float value[N];
};

// Every thread of the block must call it (none may have returned), with the same targets.
template <int N>
__device__ __forceinline__ void block_max_to(BlockMax<N> m) {
  static_assert(kBlock % 32 == 0 && kBlock <= 1024, "a block of whole warps");
  __shared__ float warp_max[N][kBlock / 32];
  const int lane = threadIdx.x & 31, warp = threadIdx.x >> 5;
  for (int j = 0; j < N; ++j) {
    float v = m.value[j];
    for (int o = 16; o > 0; o >>= 1) v = fmaxf(v, __shfl_xor_sync(0xffffffffu, v, o));
    if (lane == 0) warp_max[j][warp] = v;
  }
  __syncthreads();
  if (warp != 0) return;
  for (int j = 0; j < N; ++j) {
    float v = lane < int(blockDim.x >> 5) ? warp_max[j][lane] : 0.f;
    for (int o = 16; o > 0; o >>= 1) v = fmaxf(v, __shfl_xor_sync(0xffffffffu, v, o));
    if (lane == 0 && v > 0.f && m.target[j]) atomicMax(m.target[j], __float_as_uint(v));
  }
}

}  // namespace sph::cuda
