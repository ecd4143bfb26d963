#pragma once
// The constants of one run that every backend builds from the case the same way: the pair law's,
// the guard's limits, and the boundary bodies' motions.
#include <vector>

#include "sph/engine/config.hpp"
#include "sph/engine/solver.hpp"
#include "sph/physics/fluid_interaction.hpp"
#include "sph/physics/integration.hpp"

namespace sph {

template <class F>
PairParams<F> make_pair_params(const SimulationConfig& cfg, const ResolvedParams& r) {
  constexpr int D = F::dim;
  const float h = float(r.h);
  PairParams<F> p{typename F::Kernel(h), {}, {}, h, 0.01f * h * h, float(r.c0), float(r.mass)};
  if constexpr (F::Viscosity::type == ViscosityType::kArtificial) p.viscosity.alpha = float(cfg.alpha);
  if constexpr (F::Viscosity::type == ViscosityType::kLaminar) p.viscosity.nu = float(cfg.nu);
  const float dhc2 = float(2.0 * cfg.delta * r.h * r.c0);
  if constexpr (F::Diffusion::type == DensityDiffusionType::kMolteni) p.diffusion.delta_h_c0_2 = dhc2;
  if constexpr (F::Diffusion::type == DensityDiffusionType::kFourtakas) {
    const TaitEos eos(float(cfg.rho0), float(r.c0), float(cfg.gamma));
    p.diffusion.delta_h_c0_2 = dhc2;
    p.diffusion.rho0 = float(cfg.rho0);
    p.diffusion.inv_gamma = float(1.0 / cfg.gamma);
    for (int d = 0; d < D; ++d)
      p.diffusion.minus_rho0_g_over_b[d] = cfg.periodic[d] ? 0.f : float(-cfg.rho0 * cfg.gravity[d] / eos.b);
  }
  return p;
}

template <int D>
StateLimits<D> make_state_limits(const SimulationConfig& cfg, const ResolvedParams& r) {
  StateLimits<D> l{};
  for (int d = 0; d < D; ++d) {
    l.lo[d] = r.domain.min[d];
    l.hi[d] = r.domain.max[d];
    l.periodic[d] = cfg.periodic[d];
  }
  l.rho0 = cfg.rho0;
  l.max_density_error = cfg.max_density_error;
  return l;
}

inline std::vector<PrescribedMotion> make_motions(const InitialParticles& scene) {
  std::vector<PrescribedMotion> m;
  for (const auto& x : scene.motions)
    m.push_back({{x.velocity[0], x.velocity[1], x.velocity[2]}, x.start_time, x.stop_time});
  return m;
}

}  // namespace sph
