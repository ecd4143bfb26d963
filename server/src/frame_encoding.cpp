#include "sph/server/frame_encoding.hpp"

#include <bit>
#include <cmath>
#include <cstring>

namespace sph::server {
namespace {

static_assert(std::endian::native == std::endian::little, "the frame format is little-endian, as the host");

template <class T>
void put(std::string& out, std::size_t at, T v) {
  std::memcpy(out.data() + at, &v, sizeof v);
}

}  // namespace

std::string encode_frame(const Frame& f, std::size_t max_particles, std::int64_t index, std::int64_t sequence) {
  const std::size_t stride = max_particles == 0 || f.n <= max_particles ? 1 : (f.n + max_particles - 1) / max_particles;
  const std::size_t n = f.n == 0 ? 0 : (f.n + stride - 1) / stride;
  const bool phased = f.phase.size() == f.n && f.n > 0;
  const bool with_density = f.rho.size() == f.n;
  const std::size_t bytes_i8 = (n * (phased ? 2 : 1) + 3) / 4 * 4;
  std::string out(kFrameHeaderBytes + 4 * n * 6 + bytes_i8, '\0');
  std::memcpy(out.data(), "SPHF", 4);
  put(out, 4, kFrameFormatVersion);
  put(out, 8, std::uint32_t(n));
  put(out, 12, std::uint32_t(f.n));
  put(out, 16, f.time);
  put(out, 24, index);
  put(out, 32, sequence);
  put(out, 40, std::uint32_t(phased ? 1 : 0));
  auto* pos = reinterpret_cast<float*>(out.data() + kFrameHeaderBytes);
  float* speed = pos + 3 * n;
  float* pressure = speed + n;
  float* density = pressure + n;
  auto* kind = reinterpret_cast<std::int8_t*>(density + n);
  std::int8_t* phase = kind + n;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = k * stride;
    for (int d = 0; d < 3; ++d) pos[3 * k + d] = float(f.pos[3 * i + d]);
    const float* v = &f.vel[3 * i];
    speed[k] = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    pressure[k] = f.pressure[i];
    density[k] = with_density ? f.rho[i] : 0.0f;
    kind[k] = std::int8_t(f.kind[i]);
    if (phased) phase[k] = std::int8_t(f.phase[i]);
  }
  return out;
}

}  // namespace sph::server
