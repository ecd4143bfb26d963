#pragma once
// Tait equation of state (Monaghan 1994; Batchelor 1967; docs/physics.md):
//   P = B [(ρ/ρ0)^γ - 1],  B = c0² ρ0 / γ.
// γ = 7 is special-cased with multiplications: the general path is one powf per particle.
#include <cmath>

#include "sph/physics/qualifiers.hpp"

namespace sph {

struct TaitEos {
  float rho0;   // reference density, kg/m³
  float c0;     // reference (numerical) speed of sound, m/s
  float gamma;  // polytropic index
  float b;      // stiffness B = c0² ρ0 / γ, Pa

  TaitEos() = default;
  TaitEos(float rho0_, float c0_, float gamma_)
      : rho0(rho0_), c0(c0_), gamma(gamma_), b(c0_ * c0_ * rho0_ / gamma_) {}

  SPH_HD float pressure(float rho) const {
    const float x = rho / rho0;
    if (gamma == 7.f) {
      const float x2 = x * x;
      const float x3 = x2 * x;
      return b * (x3 * x3 * x - 1.f);
    }
    return b * (powf(x, gamma) - 1.f);
  }

  // Inverse: ρ = ρ0 (1 + P/B)^(1/γ). Used to set hydrostatic initial densities.
  SPH_HD float density(float p) const { return rho0 * powf(1.f + p / b, 1.f / gamma); }

  // Local speed of sound c = sqrt(dP/dρ) = c0 (ρ/ρ0)^((γ-1)/2).
  SPH_HD float sound_speed(float rho) const {
    return c0 * powf(rho / rho0, 0.5f * (gamma - 1.f));
  }
};

}  // namespace sph
