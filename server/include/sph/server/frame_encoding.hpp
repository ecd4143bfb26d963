#pragma once
// A frame as the bytes a browser reads straight into typed arrays (the dashboard's particle
// view): no JSON numbers, little-endian, every array 4-byte aligned.
//
//   offset  type        what
//   0       char[4]     "SPHF"
//   4       uint32      format version (1)
//   8       uint32      n, particles in this subsample
//   12      uint32      total, particles of the frame before subsampling
//   16      float64     time, s
//   24      int64       frame index (0, 1, ... in output order)
//   32      int64       event sequence number of the frame (0 for a stored frame)
//   40      uint32      flags: bit 0, a phase array follows the kind array
//   44      uint32      0
//   48      float32[3n] position, m (x, y, z)
//   ...     float32[n]  |velocity|, m/s
//   ...     float32[n]  pressure, Pa
//   ...     float32[n]  density, kg/m³
//   ...     int8[n]     kind: 0 wall, 1 fluid, others open-boundary buffers
//   ...     int8[n]     phase (when flag bit 0), padded with zeros to a multiple of 4
#include <cstddef>
#include <cstdint>
#include <string>

#include "sph/engine/solver.hpp"

namespace sph::server {

inline constexpr std::uint32_t kFrameFormatVersion = 1;
inline constexpr std::size_t kFrameHeaderBytes = 48;

// Every stride-th particle of `f`, stride the least that keeps at most `max_particles`
// (0: all of them).
std::string encode_frame(const Frame& f, std::size_t max_particles, std::int64_t index, std::int64_t sequence);

}  // namespace sph::server
