// The CPU solver's passes for every 3D two-phase feature combination (the solver itself is
// compiled in cpu_solver_3d.cpp).
#include <memory>

#include "cpu_solver.hpp"
#include "sph/engine/feature_dispatch.hpp"

namespace sph::cpu {

std::unique_ptr<Solver> make_cpu_solver_3d_two_phase(const SimulationConfig& cfg, const ResolvedParams& prm,
                                                    const InitialParticles& scene) {
  auto passes = dispatch_two_phase_features<3>(cfg, [&](auto features) -> std::unique_ptr<const CpuPasses<3>> {
    return std::make_unique<FeaturePasses<decltype(features)>>(cfg, prm);
  });
  return std::make_unique<CpuSolver<3>>(cfg, prm, scene, std::move(passes));
}

}  // namespace sph::cpu
