// The CPU solver in 3D (compiled here, once) and its passes for every single-phase feature
// combination (one translation unit per dimension and phase model, so they compile in parallel).
#include <memory>

#include "cpu_solver.hpp"
#include "sph/engine/feature_dispatch.hpp"

namespace sph::cpu {

template class CpuSolver<3>;

std::unique_ptr<Solver> make_cpu_solver_3d(const SimulationConfig& cfg, const ResolvedParams& prm,
                                          const InitialParticles& scene) {
  auto passes = dispatch_single_phase_features<3>(cfg, [&](auto features) -> std::unique_ptr<const CpuPasses<3>> {
    return std::make_unique<FeaturePasses<decltype(features)>>(cfg, prm);
  });
  return std::make_unique<CpuSolver<3>>(cfg, prm, scene, std::move(passes));
}

}  // namespace sph::cpu
