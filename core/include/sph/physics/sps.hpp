#pragma once
// Sub-particle-scale (SPS) turbulence, the Smagorinsky closure of Gotoh et al. (2001) as
// Dalrymple & Rogers (2006) and DualSPHysics write it (Carvalho 2021, §3.3.1):
//   τ_ij / ρ = 2 ν_t (S_ij - S_kk δ_ij / 3) - (2/3) C_I Δ² |S|² δ_ij,   ν_t = (C_s Δ)² |S|,
//   S_ij = (∂v_i/∂x_j + ∂v_j/∂x_i)/2,  |S| = sqrt(2 S_ij S_ij),  Δ = dp, C_s = 0.12, C_I = 0.0066;
//   dv_a/dt += Σ_b m_b (τ_a/ρ_a² + τ_b/ρ_b²) · ∇_a W_ab,
// with ∇v_a = Σ_b V_b (v_b - v_a) ⊗ ∇_a W_ab over fluid neighbours (a pre-pass).
#include <cmath>

#include "sph/physics/qualifiers.hpp"
#include "sph/physics/surface_tension.hpp"
#include "sph/physics/vec.hpp"

namespace sph {

// One fluid neighbour's share of ∇v_a (grad[i][j] = ∂v_i/∂x_j).
template <int D>
SPH_HD void velocity_gradient_pair(float vol_b, float fac, const Vec<D>& r_ab, const Vec<D>& v_ba,
                                   float (&grad)[D][D]) {
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j) grad[i][j] += vol_b * v_ba[i] * fac * r_ab[j];
}

// τ_a from ∇v_a; smag = (C_s Δ)², blin = (2/3) C_I Δ².
template <int D>
SPH_HD SymTensor<D> sps_stress(const float (&grad)[D][D], float rho, float smag, float blin) {
  float s[D][D];
  float ss = 0.f, trace = 0.f;
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j) {
      s[i][j] = 0.5f * (grad[i][j] + grad[j][i]);
      ss += s[i][j] * s[i][j];
    }
  for (int i = 0; i < D; ++i) trace += s[i][i];
  const float s2 = 2.f * ss;  // |S|²
  const float nu_t = smag * sqrtf(s2);
  SymTensor<D> t;
  for (int i = 0; i < D; ++i)
    for (int j = i; j < D; ++j)
      t.c[SymTensor<D>::index(i, j)] =
          rho * (2.f * nu_t * (s[i][j] - (i == j ? trace / 3.f : 0.f)) - (i == j ? blin * s2 : 0.f));
  return t;
}

// The SPS acceleration a gets from fluid neighbour b (mass m_b).
template <int D>
SPH_HD Vec<D> sps_pair(const SymTensor<D>& tau_a, const SymTensor<D>& tau_b, float mass_b, float rho_a, float rho_b,
                       float fac, const Vec<D>& r_ab) {
  const float ia = 1.f / (rho_a * rho_a), ib = 1.f / (rho_b * rho_b);
  Vec<D> r;
  for (int i = 0; i < D; ++i) {
    float s = 0.f;
    for (int j = 0; j < D; ++j) s += (tau_a(i, j) * ia + tau_b(i, j) * ib) * r_ab[j];
    r[i] = mass_b * fac * s;
  }
  return r;
}

}  // namespace sph
