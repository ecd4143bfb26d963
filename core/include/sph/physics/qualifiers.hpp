#pragma once
// One qualifier for functions shared by the OpenMP loops and the CUDA kernels (docs/architecture.md).
// Empty when the translation unit is not compiled by nvcc.
#if defined(__CUDACC__)
#define SPH_HD __host__ __device__ __forceinline__
#else
#define SPH_HD inline
#endif
