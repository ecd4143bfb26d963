#pragma once
// Density diffusion (delta-SPH) added to the continuity equation (docs/physics.md).
//
// Molteni & Colagrossi (2009):
//   dρ_a/dt += δ h c0 Σ_b ψ_ab · ∇_a W_ab V_b,   ψ_ab = 2 (ρ_b - ρ_a) r_ba / (r² + η²),  V_b = m_b/ρ_b.
// With r_ba = -r_ab and ∇_a W_ab = r_ab F:  ψ_ab·∇_a W_ab = -2 (ρ_b - ρ_a) r² F / (r² + η²),
// positive when the neighbour is denser (F < 0), so the term smooths density.
//
// Fourtakas et al. (2019) subtract the hydrostatic part of the density difference, so that the
// diffusion does not act against the hydrostatic gradient near the bottom:
//   (ρ_b - ρ_a)  →  (ρ_b - ρ_a) - ρ^H_ba,   ρ^H_ba = ρ0 [(1 + ΔP^H_ba / B)^(1/γ) - 1],
//   ΔP^H_ba = P^H_b - P^H_a = -ρ0 g·r_ab   (hydrostatic pressure grows along g).
// A pair is within 2h, so x = ΔP^H/B is ~1e-3; we expand (1+x)^(1/γ) - 1 to second order
// (relative error ~x³, below float round-off) instead of one powf per pair.
// As in DualSPHysics' "DDT2", Fourtakas' form is applied between fluid particles only.
#include "sph/physics/qualifiers.hpp"
#include "sph/physics/vec.hpp"

namespace sph {

enum class DensityDiffusionType { kNone, kMolteni, kFourtakas };

struct NoDensityDiffusion {
  static constexpr DensityDiffusionType type = DensityDiffusionType::kNone;
};

struct MolteniDensityDiffusion {
  static constexpr DensityDiffusionType type = DensityDiffusionType::kMolteni;
  float delta_h_c0_2;  // 2 δ h c0, m²/s

  // Contribution to dρ_a/dt per unit neighbour mass, given (ρ_b - ρ_a).
  SPH_HD float term(float drho_ba, float r2, float grad_factor, float rho_b, float eta2) const {
    return -delta_h_c0_2 * drho_ba * r2 * grad_factor / ((r2 + eta2) * rho_b);
  }
};

template <int D>
struct FourtakasDensityDiffusion {
  static constexpr DensityDiffusionType type = DensityDiffusionType::kFourtakas;
  float delta_h_c0_2;    // 2 δ h c0, m²/s
  float rho0;            // kg/m³
  float inv_gamma;       // 1/γ
  float minus_rho0_g_over_b[D];  // -ρ0 g / B, 1/m

  // ρ^H_ba for the pair separation r_ab.
  SPH_HD float hydrostatic_drho(const Vec<D>& r_ab) const {
    float x = 0.f;
    for (int i = 0; i < D; ++i) x += minus_rho0_g_over_b[i] * r_ab[i];
    // (1+x)^(1/γ) - 1 ≈ x/γ + (1/γ)(1/γ - 1) x²/2
    return rho0 * x * inv_gamma * (1.f + 0.5f * (inv_gamma - 1.f) * x);
  }

  SPH_HD float term(float drho_ba, const Vec<D>& r_ab, float r2, float grad_factor, float rho_b,
                    float eta2) const {
    const float dyn = drho_ba - hydrostatic_drho(r_ab);
    return -delta_h_c0_2 * dyn * r2 * grad_factor / ((r2 + eta2) * rho_b);
  }
};

}  // namespace sph
