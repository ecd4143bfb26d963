// The CUDA entry points of a build without CUDA: it runs on the CPU only.
#include <stdexcept>

#include "sph/engine/solver.hpp"

namespace sph {

bool cuda_available() { return false; }
int cuda_device_count() { return 0; }
std::string cuda_device_name(int) { return ""; }

std::unique_ptr<Solver> make_cuda_solver(const SimulationConfig&, const ResolvedParams&, const InitialParticles&, int) {
  throw std::runtime_error("this build has no CUDA backend (configure where nvcc is found, or with -DSPH_CUDA=ON)");
}

}  // namespace sph
