#pragma once
// Viscosity laws (docs/physics.md). Each returns the acceleration it adds to particle a from
// neighbour b, per unit neighbour mass m_b, given the pair geometry. η² = 0.01 h².
#include "sph/physics/qualifiers.hpp"
#include "sph/physics/vec.hpp"

namespace sph {

enum class ViscosityType { kArtificial, kLaminar, kLaminarSps };

// Whether a law carries the laminar term (plain laminar, or laminar + SPS turbulence).
SPH_HD constexpr bool has_laminar_term(ViscosityType t) {
  return t == ViscosityType::kLaminar || t == ViscosityType::kLaminarSps;
}

// Artificial viscosity, Monaghan (1992):
//   Π_ab = -α c̄_ab μ_ab / ρ̄_ab  when v_ab·r_ab < 0, else 0;  μ_ab = h v_ab·r_ab / (r² + η²).
// It enters the pressure bracket: dv_a/dt += -m_b Π_ab ∇_a W_ab.
// c̄_ab is the mean of the two phases' reference sound speeds (c0), as in DualSPHysics; the
// local value differs from it by (ρ/ρ0)^3 - 1, under 3% at the 1% density variation WCSPH keeps.
struct ArtificialViscosity {
  static constexpr ViscosityType type = ViscosityType::kArtificial;
  float alpha;  // dimensionless

  // Returns Π_ab (m²/s² per (kg/m³)... i.e. the same units as P/ρ²·ρ); vr = v_ab·r_ab.
  SPH_HD float pi_ab(float vr, float r2, float h, float eta2, float c_mean, float rho_mean) const {
    if (vr >= 0.f) return 0.f;
    const float mu = h * vr / (r2 + eta2);
    return -alpha * c_mean * mu / rho_mean;
  }
};

// Laminar viscosity, Lo & Shao (2002) / Morris et al. (1997) form:
//   dv_a/dt += m_b [4 ν0 (r_ab·∇_a W_ab) / ((ρ_a + ρ_b)(r² + η²))] v_ab.
// With ∇_a W_ab = r_ab F(r), r_ab·∇_a W_ab = r² F.
struct LaminarViscosity {
  static constexpr ViscosityType type = ViscosityType::kLaminar;
  float nu;  // kinematic viscosity ν0, m²/s

  // Scalar coefficient c such that dv_a/dt += m_b c v_ab.
  SPH_HD float coefficient(float r2, float grad_factor, float rho_a, float rho_b,
                           float eta2) const {
    return 4.f * nu * r2 * grad_factor / ((rho_a + rho_b) * (r2 + eta2));
  }
};

// Laminar viscosity plus the sub-particle-scale (SPS) turbulence stress (Gotoh et al. 2001;
// Dalrymple & Rogers 2006; Carvalho 2021, §3.3.1), DualSPHysics' "laminar + SPS": the laminar term as
// above, and the Smagorinsky stress in physics/sps.hpp.
struct LaminarSpsViscosity {
  static constexpr ViscosityType type = ViscosityType::kLaminarSps;
  float nu;        // ν0, m²/s
  float smag;      // (C_s Δ)², m² (C_s = 0.12, Δ = dp)
  float blin;      // (2/3) C_I Δ², m² (C_I = 0.0066)

  SPH_HD float coefficient(float r2, float grad_factor, float rho_a, float rho_b, float eta2) const {
    return 4.f * nu * r2 * grad_factor / ((rho_a + rho_b) * (r2 + eta2));
  }
};

}  // namespace sph
