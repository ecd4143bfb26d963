#pragma once
// Maps a case's runtime choices to the compile-time Features type once, at start (docs/architecture.md:
// a scene pays only for the terms it uses). `fn` is a generic lambda taking a Features value;
// every backend uses this same table, so adding a term's variant means adding one branch here.
//
// What is compiled (per dimension and backend): kernel × viscosity (artificial, laminar, laminar +
// SPS) × density diffusion × shifting
// for one phase; for two phases also surface tension on/off, with δ-SPH none or Fourtakas (the
// Molteni form has no hydrostatic correction, and within a layered phase it drives the very
// drift Fourtakas removes; caselib/ refuses it for two phases).
#include <stdexcept>
#include <utility>

#include "sph/model/config.hpp"
#include "sph/physics/fluid_interaction.hpp"

namespace sph {

template <int D, class K, class V, class Diff, class Phase, class Fn>
decltype(auto) dispatch_shifting(const SimulationConfig& c, Fn&& fn) {
  if (c.shifting.mode != ShiftingMode::kNone) return fn(Features<D, K, V, Diff, Phase, LindShifting>{});
  return fn(Features<D, K, V, Diff, Phase, NoShifting>{});
}

template <int D, class K, class V, class Phase, class Fn>
decltype(auto) dispatch_diffusion(const SimulationConfig& c, Fn&& fn) {
  switch (c.diffusion) {
    case DensityDiffusionType::kNone:
      return dispatch_shifting<D, K, V, NoDensityDiffusion, Phase>(c, std::forward<Fn>(fn));
    case DensityDiffusionType::kMolteni:
      if constexpr (Phase::multiphase) {
        throw std::invalid_argument("density_diffusion: molteni is not available with two phases; use fourtakas");
      } else {
        return dispatch_shifting<D, K, V, MolteniDensityDiffusion, Phase>(c, std::forward<Fn>(fn));
      }
    case DensityDiffusionType::kFourtakas:
      return dispatch_shifting<D, K, V, FourtakasDensityDiffusion<D>, Phase>(c, std::forward<Fn>(fn));
  }
  throw std::invalid_argument("unknown density diffusion");
}

template <int D, class K, class Phase, class Fn>
decltype(auto) dispatch_viscosity(const SimulationConfig& c, Fn&& fn) {
  if (c.viscosity == ViscosityType::kLaminar)
    return dispatch_diffusion<D, K, LaminarViscosity, Phase>(c, std::forward<Fn>(fn));
  if (c.viscosity == ViscosityType::kLaminarSps)
    return dispatch_diffusion<D, K, LaminarSpsViscosity, Phase>(c, std::forward<Fn>(fn));
  return dispatch_diffusion<D, K, ArtificialViscosity, Phase>(c, std::forward<Fn>(fn));
}

template <int D, class Phase, class Fn>
decltype(auto) dispatch_kernel(const SimulationConfig& c, Fn&& fn) {
  if (c.kernel == KernelType::kCubicSpline)
    return dispatch_viscosity<D, CubicSplineKernel<D>, Phase>(c, std::forward<Fn>(fn));
  return dispatch_viscosity<D, WendlandC2Kernel<D>, Phase>(c, std::forward<Fn>(fn));
}

// One phase; the dimension fixed by the caller (each dimension and phase model is compiled in
// its own translation unit, so they build in parallel).
template <int D, class Fn>
decltype(auto) dispatch_single_phase_features(const SimulationConfig& c, Fn&& fn) {
  return dispatch_kernel<D, SinglePhase>(c, std::forward<Fn>(fn));
}

template <int D, class Fn>
decltype(auto) dispatch_two_phase_features(const SimulationConfig& c, Fn&& fn) {
  if (c.multiphase.surface_tension > 0) return dispatch_kernel<D, TwoPhase<true>>(c, std::forward<Fn>(fn));
  return dispatch_kernel<D, TwoPhase<false>>(c, std::forward<Fn>(fn));
}

}  // namespace sph
