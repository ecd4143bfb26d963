// Entry points of the CUDA backend: device discovery and the solver factory.
#include <cuda_runtime.h>

#include <memory>
#include <stdexcept>

#include "sph/engine/solver.hpp"

namespace sph {
namespace cuda {
std::unique_ptr<Solver> make_cuda_solver_2d(const SimulationConfig&, const ResolvedParams&, const InitialParticles&, int);
std::unique_ptr<Solver> make_cuda_solver_3d(const SimulationConfig&, const ResolvedParams&, const InitialParticles&, int);
std::unique_ptr<Solver> make_cuda_solver_2d_two_phase(const SimulationConfig&, const ResolvedParams&,
                                                      const InitialParticles&, int);
std::unique_ptr<Solver> make_cuda_solver_3d_two_phase(const SimulationConfig&, const ResolvedParams&,
                                                      const InitialParticles&, int);
}  // namespace cuda

bool cuda_available() {
  int n = 0;
  if (cudaGetDeviceCount(&n) != cudaSuccess) {
    cudaGetLastError();  // clear the sticky "no device" error
    return false;
  }
  return n > 0;
}

int cuda_device_count() {
  int n = 0;
  if (cudaGetDeviceCount(&n) != cudaSuccess) {
    cudaGetLastError();
    return 0;
  }
  return n;
}

std::string cuda_device_name(int device_index) {
  cudaDeviceProp p{};
  if (cudaGetDeviceProperties(&p, device_index) != cudaSuccess) return "";
  return p.name;
}

std::unique_ptr<Solver> make_cuda_solver(const SimulationConfig& cfg, const ResolvedParams& prm,
                                         const InitialParticles& scene, int device_index) {
  if (!cuda_available()) throw std::runtime_error("no CUDA GPU is visible to this process");
  const bool two = cfg.two_phase();
  if (cfg.dims == 2)
    return two ? cuda::make_cuda_solver_2d_two_phase(cfg, prm, scene, device_index)
               : cuda::make_cuda_solver_2d(cfg, prm, scene, device_index);
  if (cfg.dims == 3)
    return two ? cuda::make_cuda_solver_3d_two_phase(cfg, prm, scene, device_index)
               : cuda::make_cuda_solver_3d(cfg, prm, scene, device_index);
  throw std::invalid_argument("dims must be 2 or 3");
}

}  // namespace sph
