#pragma once
// Checkpoints: the full state of a run (with the integrator's history), so a run stopped at any
// moment (cancel, daemon restart) goes on from its last checkpoint. One HDF5 file, written to a
// temporary name and renamed, so a checkpoint on disk is always whole.
#include <cstdint>
#include <string>
#include <vector>

namespace sph {

struct Checkpoint {
  double time = 0;  // s
  long steps = 0;
  std::size_t n = 0;
  std::vector<double> pos;       // 3n, m, initial-scene order
  std::vector<float> vel;        // 3n, m/s
  std::vector<float> vel_old;    // 3n, Verlet's v^{n-1} (Symplectic rewrites it before use)
  std::vector<float> rho;        // n
  std::vector<float> rho_old;    // n
  std::vector<std::int32_t> kind, body;  // n
  std::vector<std::uint8_t> zone;        // n, open-boundary runs (Zone); else empty
};

void write_checkpoint(const std::string& path, const Checkpoint& c);
Checkpoint read_checkpoint(const std::string& path);

}  // namespace sph
