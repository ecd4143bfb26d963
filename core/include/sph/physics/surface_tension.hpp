#pragma once
// Surface tension by the capillary stress tensor (Lafaurie et al. 1994; Hu & Adams 2006; seed
// §3.3; docs/physics.md). With the colour C = 1 in phase 1 and 0 in phase 0:
//   ∇C_a = Σ_b V_b (C_b - C_a) ∇_a W_ab        (fluid neighbours; zero without other-phase ones)
//   Π_a  = σ (|∇C_a|²/d · I - ∇C_a ⊗ ∇C_a) / |∇C_a|
//   dv_a/dt += Σ_b m_b (Π_b - Π_a)/(ρ_a ρ_b) · ∇_a W_ab
// The divergence is the difference form, exact for a uniform Π (the SPH gradient of Monaghan 2005,
// Rep. Prog. Phys. 68, 1703, that vanishes for a constant field). The symmetric form
// Σ_b m_b (Π_a + Π_b)/(ρ_a ρ_b)·∇_a W_ab of Hu & Adams 2006 conserves momentum exactly but carries
// 2Π_a·Σ_b V_b ∇_a W_ab/ρ_a, which a disordered interface does not zero: about σ/h² against the
// physical σ/(R h), so it grows under refinement. A drop at rest (docs/validation.md) showed it:
// at R/40 its spurious currents grew to 12 times R/20's with the symmetric form and fall below
// R/20's with this one; momentum is then conserved to the kernel sums' accuracy.
// Π is the traceless part of the tension tensor σ(I - n⊗n)|∇C|; their difference is isotropic
// and zero on both sides of the interface, so it changes no pressure jump (a drop still carries
// Δp = σ/R in 2D). The sign: Π acts like a stress (tension), the opposite of pressure's.
// Only particles with neighbours of the other phase have Π ≠ 0; the others skip the term.
#include <cmath>

#include "sph/physics/qualifiers.hpp"
#include "sph/physics/vec.hpp"

namespace sph {

// A symmetric D×D tensor, upper triangle row by row: 2D (xx, xy, yy), 3D (xx, xy, xz, yy, yz, zz).
template <int D>
struct SymTensor {
  static constexpr int kSize = D * (D + 1) / 2;
  float c[kSize];

  SPH_HD static SymTensor zero() {
    SymTensor t{};
    for (int i = 0; i < kSize; ++i) t.c[i] = 0.f;
    return t;
  }
  SPH_HD static constexpr int index(int i, int j) {
    // row i of the upper triangle starts at i·D - i(i-1)/2
    return i <= j ? i * D - i * (i - 1) / 2 + (j - i) : j * D - j * (j - 1) / 2 + (i - j);
  }
  SPH_HD float operator()(int i, int j) const { return c[index(i, j)]; }
  SPH_HD bool is_zero() const {
    bool z = true;
    for (int i = 0; i < kSize; ++i) z = z && c[i] == 0.f;
    return z;
  }
};

// Colour of a fluid particle of phase `phase`.
SPH_HD float colour(int phase) { return phase == 1 ? 1.f : 0.f; }

// One neighbour's share of ∇C_a; `fac` the kernel's grad factor, `vol_b` = m_b/ρ_b.
template <int D>
SPH_HD void colour_gradient_pair(float vol_b, float fac, const Vec<D>& r_ab, int phase_a, int phase_b,
                                 Vec<D>& grad) {
  const float dc = colour(phase_b) - colour(phase_a);
  if (dc != 0.f) grad += (vol_b * dc * fac) * r_ab;
}

// Π_a from ∇C_a; zero where |∇C_a| is below `min_grad` (1/m), i.e. away from the interface.
template <int D>
SPH_HD SymTensor<D> capillary_tensor(const Vec<D>& grad, float sigma, float min_grad) {
  SymTensor<D> t = SymTensor<D>::zero();
  const float g2 = dot(grad, grad);
  if (!(g2 > min_grad * min_grad)) return t;
  const float inv = sigma / sqrtf(g2);
  for (int i = 0; i < D; ++i)
    for (int j = i; j < D; ++j)
      t.c[SymTensor<D>::index(i, j)] = inv * ((i == j ? g2 / float(D) : 0.f) - grad[i] * grad[j]);
  return t;
}

// (B - A)·v
template <int D>
SPH_HD Vec<D> difference_dot(const SymTensor<D>& a, const SymTensor<D>& b, const Vec<D>& v) {
  Vec<D> r;
  for (int i = 0; i < D; ++i) {
    float s = 0.f;
    for (int j = 0; j < D; ++j) s += (b(i, j) - a(i, j)) * v[j];
    r[i] = s;
  }
  return r;
}

// The capillary acceleration a gets from fluid neighbour b; m_b of b's phase.
template <int D>
SPH_HD Vec<D> capillary_pair(const SymTensor<D>& pi_a, const SymTensor<D>& pi_b, float mass_b, float rho_a,
                             float rho_b, float fac, const Vec<D>& r_ab) {
  return (mass_b * fac / (rho_a * rho_b)) * difference_dot(pi_a, pi_b, r_ab);
}

// Capillary time-step limit (Brackbill et al. 1992): 0.25 sqrt(ρ̄ h³ / (2π σ)), ρ̄ the mean of
// the two phases' ρ0.
inline double capillary_dt(double rho_mean, double h, double sigma) {
  return 0.25 * std::sqrt(rho_mean * h * h * h / (2.0 * 3.14159265358979323846 * sigma));
}

}  // namespace sph
