#include <memory>
#include <stdexcept>

#include "sph/engine/solver.hpp"

namespace sph {
namespace cpu {
std::unique_ptr<Solver> make_cpu_solver_2d(const SimulationConfig&, const ResolvedParams&,
                                           const InitialParticles&);
std::unique_ptr<Solver> make_cpu_solver_3d(const SimulationConfig&, const ResolvedParams&,
                                           const InitialParticles&);
std::unique_ptr<Solver> make_cpu_solver_2d_two_phase(const SimulationConfig&, const ResolvedParams&,
                                                     const InitialParticles&);
std::unique_ptr<Solver> make_cpu_solver_3d_two_phase(const SimulationConfig&, const ResolvedParams&,
                                                     const InitialParticles&);
}  // namespace cpu

std::unique_ptr<Solver> make_cpu_solver(const SimulationConfig& cfg, const ResolvedParams& prm,
                                        const InitialParticles& scene) {
  const bool two = cfg.two_phase();
  if (cfg.dims == 2) return two ? cpu::make_cpu_solver_2d_two_phase(cfg, prm, scene) : cpu::make_cpu_solver_2d(cfg, prm, scene);
  if (cfg.dims == 3) return two ? cpu::make_cpu_solver_3d_two_phase(cfg, prm, scene) : cpu::make_cpu_solver_3d(cfg, prm, scene);
  throw std::invalid_argument("dims must be 2 or 3");
}

std::unique_ptr<Solver> make_solver(DeviceChoice choice, const SimulationConfig& cfg,
                                    const ResolvedParams& prm, const InitialParticles& scene,
                                    int cuda_device) {
  if (choice == DeviceChoice::kCuda || (choice == DeviceChoice::kAuto && cuda_available()))
    return make_cuda_solver(cfg, prm, scene, cuda_device);
  return make_cpu_solver(cfg, prm, scene);
}

}  // namespace sph
