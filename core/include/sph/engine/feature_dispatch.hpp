#pragma once
// Maps a case's runtime choices to the compile-time Features type once, at start (DESIGN.md:
// a scene pays only for the terms it uses). `fn` is a generic lambda taking a Features value;
// every backend uses this same table, so adding a term's variant means adding one branch here.
#include <stdexcept>
#include <utility>

#include "sph/engine/config.hpp"
#include "sph/physics/fluid_interaction.hpp"

namespace sph {

template <int D, class K, class V, class Fn>
decltype(auto) dispatch_diffusion(const SimulationConfig& c, Fn&& fn) {
  switch (c.diffusion) {
    case DensityDiffusionType::kNone: return fn(Features<D, K, V, NoDensityDiffusion>{});
    case DensityDiffusionType::kMolteni: return fn(Features<D, K, V, MolteniDensityDiffusion>{});
    case DensityDiffusionType::kFourtakas:
      return fn(Features<D, K, V, FourtakasDensityDiffusion<D>>{});
  }
  throw std::invalid_argument("unknown density diffusion");
}

template <int D, class K, class Fn>
decltype(auto) dispatch_viscosity(const SimulationConfig& c, Fn&& fn) {
  if (c.viscosity == ViscosityType::kLaminar)
    return dispatch_diffusion<D, K, LaminarViscosity>(c, std::forward<Fn>(fn));
  return dispatch_diffusion<D, K, ArtificialViscosity>(c, std::forward<Fn>(fn));
}

// Dimension fixed by the caller (each dimension is compiled in its own translation unit).
template <int D, class Fn>
decltype(auto) dispatch_features(const SimulationConfig& c, Fn&& fn) {
  if (c.kernel == KernelType::kCubicSpline)
    return dispatch_viscosity<D, CubicSplineKernel<D>>(c, std::forward<Fn>(fn));
  return dispatch_viscosity<D, WendlandC2Kernel<D>>(c, std::forward<Fn>(fn));
}

}  // namespace sph
